# The Fujikake materials of resources/materials.yaml with the rotating crack frame
# (crack_frame: rotating), for config/convergence_rotating.yaml: the variant measured on the
# 1.2 m resolution ladder (docs/results.md); not the adopted materials. Everything else, and
# every source, as in that file.
materials:
  concrete:
    model: concrete
    compressive_strength: 42.0e6
    fracture_energy: 120.0
    cap_hardening: compaction
    crack_frame: rotating
  D10:
    model: steel
    density: 7850.0
    youngs_modulus: 2.0e11
    poisson_ratio: 0.3
    yield_strength: 295.0e6
    hardening_modulus: 2.0e9
    fracture_strain: 0.1
  D13:
    model: steel
    density: 7850.0
    youngs_modulus: 2.0e11
    poisson_ratio: 0.3
    yield_strength: 397.0e6
    hardening_modulus: 2.0e9
    fracture_strain: 0.1
  D16:
    model: steel
    density: 7850.0
    youngs_modulus: 2.0e11
    poisson_ratio: 0.3
    yield_strength: 426.0e6
    hardening_modulus: 2.0e9
    fracture_strain: 0.1
  D22:
    model: steel
    density: 7850.0
    youngs_modulus: 2.0e11
    poisson_ratio: 0.3
    yield_strength: 418.0e6
    hardening_modulus: 2.0e9
    fracture_strain: 0.1
bond:
  law: fib2010
  tau_max_factor: 2.5
  s1: 1.0e-3
  s2: 2.0e-3
  s3: 1.0e-2
  alpha: 0.4
  tau_f_ratio: 0.4
provenance:
  concrete.crack_frame: "Rots (1988) rotating crack: the crack in the principal directions of the effective stress at every step (docs/method.md); the variant of docs/validation.md, 'Rotating cracks', on the Fujikake beams; not adopted"
  bond: "fib Model Code 2010, 6.1.1, Table 6.1-1: pull-out failure, good bond conditions (tau_max = 2.5 sqrt(f_ck), s1 = 1 mm, s2 = 2 mm, s3 = clear rib spacing, alpha = 0.4, tau_f = 0.4 tau_max); s3 = 10 mm ASSUMED (rib spacing not known here)"
  concrete.compressive_strength: "UNVERIFIED: 42 MPa, commonly reported for the tests (model-assumptions §3, §6)"
  concrete.fracture_energy: "ASSUMED: within the 100-150 N/m range of model-assumptions §3"
  concrete.cap_hardening: "Holmquist, Johnson & Cook (1993), 48 MPa concrete: pores crush from p = f'c / 3 with dp/dmu = (800 - 16) MPa / (0.10 - 0.001) = 7.92 GPa (the default compaction_modulus); chosen before any beam run, adopted 2026-12-17 after its resolution ladder (docs/results.md, 'A cap that compacts')"
  concrete (other values): "defaults of model-assumptions §3: f_t = 0.33 sqrt(f'c), E = 4700 sqrt(f'c), nu = 0.2, rho = 2400"
  steel E, nu, rho: "model-assumptions §5: 200 GPa, 0.3, 7850 kg/m3"
  D10.yield_strength: "UNVERIFIED: 295 MPa (model-assumptions §6)"
  D13.yield_strength: "UNVERIFIED: 397 MPa (model-assumptions §6)"
  D16.yield_strength: "UNVERIFIED: 426 MPa (model-assumptions §6)"
  D22.yield_strength: "UNVERIFIED: 418 MPa (model-assumptions §6)"
  hardening_modulus: "ASSUMED: 1 % of E (no value in the available sources)"
  fracture_strain: "ASSUMED: 0.1 (no value in the available sources)"
