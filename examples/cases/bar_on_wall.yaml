# Demonstration elastic impact: a steel bar (20 x 20 x 100 mm) strikes a rigid wall at 5 m/s.
# 1-D wave theory: contact time 2 L / c0 = 39.6 us, contact force rho c0 A v0 = 79.3 kN,
# rebound at the impact speed.
name: bar_on_wall
description: Steel bar striking a rigid wall at 5 m/s (elastic, 1-D wave theory reference)
geometry:
  lower: [0.0, 0.0, 0.0]
  upper: [0.02, 0.02, 0.1]
  spacing: 5.0e-3
material:
  model: elastic
  density: 7850.0
  youngs_modulus: 2.0e11
  poisson_ratio: 0.3
initial_velocity: [0.0, 0.0, -5.0]
walls:
  - {name: floor, point: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0]}
probes:
  top: [0.01, 0.01, 0.1]
solver:
  artificial_viscosity: {alpha: 0.0, beta: 0.0}
time:
  end: 1.2e-4
  output_interval: 2.0e-7
