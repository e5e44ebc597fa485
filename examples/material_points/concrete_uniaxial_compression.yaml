# Example for `sphrc material`: the configured concrete in uniaxial compression, then unloading.
material:
  model: concrete
  compressive_strength: 42.0e6
spacing: 0.01
path:
  - {kind: uniaxial, axis: xx, strain: -0.004, rate: 1.0e-5, steps: 400}
  - {kind: uniaxial, axis: xx, strain: 0.001, rate: 1.0e-5, steps: 100}
