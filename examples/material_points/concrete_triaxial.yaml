# Example for `sphrc material`: a triaxial test of the configured concrete, the lateral stresses
# held at a confining pressure of 8.4 MPa (0.2 f'c) while the axial strain grows. Richart,
# Brandtzaeg & Brown (1928) measured f'c + 4.1 sigma_3 = 76 MPa for such a test; the cap as
# printed gives 0.87 f'c (docs/method.md, finding 6), `dp_calibration: triaxial` with
# `cap_height_factor: 5` gives Richart's value.
material:
  model: concrete
  compressive_strength: 42.0e6
  rate_effects: {compression: false, tension: false}
spacing: 0.01
path:
  - kind: general
    L: [[-1.0e-5, 0, 0], [0, 0, 0], [0, 0, 0]]
    duration: 1000.0
    steps: 1000
    stress_free: [yy, zz]
    held_stress: {yy: -8.4e6, zz: -8.4e6}
