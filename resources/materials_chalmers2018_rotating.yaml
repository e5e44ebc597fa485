# The Chalmers 2018 materials of resources/materials_chalmers2018.yaml with the rotating crack
# frame (crack_frame: rotating), for config/validation_rotating.yaml: the variant the decision
# rule of docs/validation.md ("Rotating cracks", 2026-12-22) judges; not the adopted materials.
# Everything else, and every source, as in that file.
materials:
  concrete:
    model: concrete
    density: 2384.0
    compressive_strength: 36.8e6
    tensile_strength: 2.821e6
    youngs_modulus: 32.53e9
    poisson_ratio: 0.2
    fracture_energy: 137.1
    cap_hardening: compaction
    crack_frame: rotating
  bar6:
    model: steel
    density: 7850.0
    youngs_modulus: 196.0e9
    poisson_ratio: 0.3
    yield_strength: 513.0e6
    hardening_modulus: 1.064e9
    fracture_strain: 0.106
bond:
  law: fib2010
  tau_max_factor: 2.5
  s1: 1.0e-3
  s2: 2.0e-3
  s3: 4.0e-3
  alpha: 0.4
  tau_f_ratio: 0.4
provenance:
  concrete.crack_frame: "Rots (1988) rotating crack: the crack in the principal directions of the effective stress at every step, so that the collision does not fix the directions the later bending needs (docs/validation.md, 'When the concrete first cracks'); a model choice made before any beam run with it (2026-12-22, the rule in docs/validation.md, 'Rotating cracks'), not adopted"
  concrete.density: "thesis Table 8.1 p100 [82]: 2384 kg/m3 (batches 2364 / 2404)"
  concrete.compressive_strength: "thesis Table 8.1 p100 [82]: f_cm = 36.8 MPa (150 mm cubes / 1.20)"
  concrete.tensile_strength: "thesis p100 [82]: Eurocode 2 f_ctm = 2.821 MPa from f_ck = f_cm - 8; the splitting-derived 4.72 MPa is judged unrealistically high by the authors"
  concrete.youngs_modulus: "thesis p100 [82]: Eurocode 2 E_cm = 32.53 GPa (not measured)"
  concrete.poisson_ratio: "ASSUMED: 0.2 (Eurocode 2 3.1.3(4))"
  concrete.fracture_energy: "thesis Table 8.1 p100 [82]: G_F = 137.1 N/m (wedge splitting)"
  concrete.cap_hardening: "Holmquist, Johnson & Cook (1993), 48 MPa concrete: pores crush from p = f'c / 3 with dp/dmu = 7.92 GPa (the default compaction_modulus), not fitted to these tests; the same cap as the Fujikake concrete (resources/materials.yaml), adopted for both on the Fujikake resolution ladder's decision rule (docs/results.md, 'A cap that compacts') before these beams were run with it (2026-12-17; the runs before it used the printed cap)"
  bar6.youngs_modulus, yield_strength: "thesis Table 8.1 p100 [82], Tables A.2-A.5: mean of 7 bar tests, E_s = 196 GPa, f_0.2 = 513 MPa"
  bar6.hardening_modulus: "derived: linear hardening from f_0.2 = 513 MPa at yield to f_u = 623 MPa at the ultimate strain 10.6 % (thesis Table 8.1): (623 - 513) MPa / (0.106 - 513 / 196000); the thesis' multi-linear curve (p234) is the sensitivity variant bar6_curve (hardening_curve) of resources/materials_chalmers2018_sensitivity.yaml; the validation keeps the linear law it was run with"
  bar6.fracture_strain: "thesis Table 8.1 p100 [82]: ultimate strain 10.6 %"
  bar6 density, poisson_ratio: "ASSUMED: 7850 kg/m3, 0.3 (steel)"
  bond: "fib Model Code 2010, 6.1.1, Table 6.1-1: pull-out failure, good bond conditions (tau_max = 2.5 sqrt(f_ck), s1 = 1 mm, s2 = 2 mm, alpha = 0.4, tau_f = 0.4 tau_max); s3 = clear rib spacing ASSUMED 4 mm for a 6 mm bar (not measured; the bars were 'not quite round', thesis p185)"
