$schema: "https://json-schema.org/draft/2020-12/schema"
title: sphrc drop-weight impact case
description: "A drop-weight test of an RC beam specimen. The solver and time sections are those of a case (case.schema.yaml)."
type: object
additionalProperties: false
required: [specimen, spacing, time]
properties:
  name: {type: string, default: impact, description: "Name of the run."}
  specimen: {type: string, description: "Specimen file (config/specimens/*.yaml), relative to the working directory."}
  materials: {type: string, default: config/materials.yaml, description: "Materials file with the concrete and steels the specimen names."}
  drop_height: {type: number, exclusiveMinimum: 0, description: "Drop height H, m; the striker meets the beam at sqrt(2 g H) (loading: drop)."}
  loading:
    type: string
    enum: [drop, displacement_control]
    default: drop
    description: "drop: a free striker with the drop mass; displacement_control: the striker moves down at loading_velocity (quasi-static bending)."
  loading_velocity: {type: number, exclusiveMinimum: 0, default: 0.05, description: "Striker speed under displacement control, m/s."}
  model: {type: string, enum: [quarter, half, full], default: quarter, description: "Modelled part of the beam (symmetry planes x = 0 and y = 0 for quarter, x = 0 for half)."}
  spacing: {type: number, exclusiveMinimum: 0, description: "Particle spacing dx, m."}
  gap: {type: number, minimum: 0, default: 0.001, description: "Initial clearance between the striker tip and the beam, m."}
  gravity: {type: array, items: {type: number}, minItems: 3, maxItems: 3, default: [0.0, 0.0, -9.81], description: "Gravitational acceleration, m/s^2."}
  snapshots:
    type: array
    items: {type: number, minimum: 0}
    default: []
    description: "Times (s) at which particle fields are saved (netCDF and a ParaView .pvd series)."
  solver: {type: object, default: {}, description: "As in a case; contact_stiffness defaults to 10 here (converged, see the Hertz test)."}
  time: {type: object, description: "As in a case: end and output_interval, s."}
