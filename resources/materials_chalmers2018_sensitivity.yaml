# The Chalmers 2018 materials (resources/materials_chalmers2018.yaml) with the concrete variants of
# the sensitivity study (config/sensitivity.yaml). Generated from that file; sources in `provenance`.
materials:
  concrete:
    model: concrete
    cap_hardening: compaction
    density: 2384.0
    compressive_strength: 36800000.0
    tensile_strength: 2821000.0
    youngs_modulus: 32530000000.0
    poisson_ratio: 0.2
    fracture_energy: 137.1
  bar6:
    model: steel
    density: 7850.0
    youngs_modulus: 196000000000.0
    poisson_ratio: 0.3
    yield_strength: 513000000.0
    hardening_modulus: 1064000000.0
    fracture_strain: 0.106
  bar6_curve:
    model: steel
    density: 7850.0
    youngs_modulus: 196000000000.0
    poisson_ratio: 0.3
    yield_strength: 513000000.0
    hardening_modulus: 1064000000.0
    fracture_strain: 0.106
    hardening_curve:
      plastic_strain: [0.0, 0.0016, 0.0036, 0.0128, 0.0272, 0.048, 0.075, 0.11]
      stress: [420.0e6, 500.0e6, 520.0e6, 560.0e6, 590.0e6, 610.0e6, 620.0e6, 623.0e6]
  concrete_ft_split:
    model: concrete
    cap_hardening: compaction
    density: 2384.0
    compressive_strength: 36800000.0
    tensile_strength: 4720000.0
    youngs_modulus: 32530000000.0
    poisson_ratio: 0.2
    fracture_energy: 137.1
  concrete_E_plus10:
    model: concrete
    cap_hardening: compaction
    density: 2384.0
    compressive_strength: 36800000.0
    tensile_strength: 2821000.0
    youngs_modulus: 35783000000
    poisson_ratio: 0.2
    fracture_energy: 137.1
  concrete_E_minus10:
    model: concrete
    cap_hardening: compaction
    density: 2384.0
    compressive_strength: 36800000.0
    tensile_strength: 2821000.0
    youngs_modulus: 29277000000
    poisson_ratio: 0.2
    fracture_energy: 137.1
bond:
  law: fib2010
  tau_max_factor: 2.5
  s1: 0.001
  s2: 0.002
  s3: 0.004
  alpha: 0.4
  tau_f_ratio: 0.4
bond_laws:  # sensitivity variants of the bond, named by a specimen's `bond` key
  perfect_bond:
    law: elastic
    stiffness: 1.0
  fib2010_other_bond:
    law: fib2010
    tau_max_factor: 1.25
    s1: 0.0018
    s2: 0.0036
    s3: 0.004
    alpha: 0.4
    tau_f_ratio: 0.4
provenance:
  concrete.density: 'thesis Table 8.1 p100 [82]: 2384 kg/m3 (batches 2364 / 2404)'
  concrete.compressive_strength: 'thesis Table 8.1 p100 [82]: f_cm = 36.8 MPa (150
    mm cubes / 1.20)'
  concrete.tensile_strength: 'thesis p100 [82]: Eurocode 2 f_ctm = 2.821 MPa from
    f_ck = f_cm - 8; the splitting-derived 4.72 MPa is judged unrealistically high
    by the authors'
  concrete.youngs_modulus: 'thesis p100 [82]: Eurocode 2 E_cm = 32.53 GPa (not measured)'
  concrete.poisson_ratio: 'ASSUMED: 0.2 (Eurocode 2 3.1.3(4))'
  concrete.fracture_energy: 'thesis Table 8.1 p100 [82]: G_F = 137.1 N/m (wedge splitting)'
  concrete (all variants).cap_hardening: 'the compaction cap of resources/materials_chalmers2018.yaml (2026-12-17); the sensitivity results in docs/validation.md were computed before it, with the printed cap'
  bar6.youngs_modulus, yield_strength: 'thesis Table 8.1 p100 [82], Tables A.2-A.5:
    mean of 7 bar tests, E_s = 196 GPa, f_0.2 = 513 MPa'
  bar6.hardening_modulus: 'derived: linear hardening from f_0.2 = 513 MPa at yield
    to f_u = 623 MPa at the ultimate strain 10.6 % (thesis Table 8.1): (623 - 513)
    MPa / (0.106 - 513 / 196000); the thesis'' multi-linear curve (p234) is bar6_curve'
  bar6.fracture_strain: 'thesis Table 8.1 p100 [82]: ultimate strain 10.6 %'
  bar6 density, poisson_ratio: 'ASSUMED: 7850 kg/m3, 0.3 (steel)'
  bond: 'fib Model Code 2010, 6.1.1, Table 6.1-1: pull-out failure, good bond conditions
    (tau_max = 2.5 sqrt(f_ck), s1 = 1 mm, s2 = 2 mm, alpha = 0.4, tau_f = 0.4 tau_max);
    s3 = clear rib spacing ASSUMED 4 mm for a 6 mm bar (not measured; the bars were
    ''not quite round'', thesis p185)'
  concrete_ft_split.tensile_strength: 'thesis Table 8.1 p100 [82]: splitting-derived
    4.72 MPa (doubted by the authors; a sensitivity variant)'
  concrete_E_plus10, concrete_E_minus10: 'sensitivity variants: the Eurocode 2 E_cm
    +-10 % (E was not measured)'
  bond_laws.perfect_bond: 'sensitivity variant: the perfect-bond limit, a stiff linear bond spring
    (k = E_c / d, the schema default), no slip dissipation'
  bond_laws.fib2010_other_bond: 'sensitivity variant: fib Model Code 2010, 6.1.1, Table 6.1-1,
    pull-out failure, all other bond conditions (tau_max = 1.25 sqrt(f_ck), s1 = 1.8 mm, s2 =
    3.6 mm, alpha = 0.4, tau_f = 0.4 tau_max); s3 as the base case'
  bar6_curve.hardening_curve: 'sensitivity variant: the thesis'' LS-DYNA input curve of the bars
    (true stress-strain, p234; resources/experiments/chalmers-2018/README.md): plastic strain
    0 / 0.0016 / 0.0036 / 0.0128 / 0.0272 / 0.048 / 0.075 / 0.11 at 420 / 500 / 520 / 560 / 590 /
    610 / 620 / 623 MPa, used as the flow stress in place of the linear hardening from f_0.2'
