$schema: "https://json-schema.org/draft/2020-12/schema"
title: sphrc 2DOF model options
description: "Options of the two-degree-of-freedom drop-weight model (src/sphrc/reduced.py, docs/reduced-model.md). The springs and masses come from the specimen and its materials; these keys only choose among stated assumptions."
type: object
additionalProperties: false
properties:
  mass_factor:
    description: "Load-mass factor K_LM of the beam's equivalent mass (simply supported, mid-span point load, Biggs 1964 Table 5.1): 'plastic' (0.33), 'elastic' (0.49) or a number."
    default: plastic
    oneOf:
      - {type: string, enum: [plastic, elastic]}
      - {type: number, exclusiveMinimum: 0, maximum: 1}
  crushing_pressure_factor: {type: number, exclusiveMinimum: 0, default: 3.0, description: "Mean contact pressure at which the concrete under the tip crushes, as a multiple of f_c (3: the bearing limit of EC2 6.7(2))."}
  striker_modulus: {type: number, exclusiveMinimum: 0, default: 2.0e+11, description: "Young's modulus of the striker, Pa (steel)."}
  striker_poisson_ratio: {type: number, minimum: 0, exclusiveMaximum: 0.5, default: 0.3, description: "Poisson's ratio of the striker (steel)."}
  strain_rate_effect: {type: boolean, default: false, description: "Raise the beam's resistance by the steel DIF (Malvar & Crawford 1998) at the estimated bar strain rate."}
  gravity: {type: boolean, default: true, description: "Gravity acts on the weight during the impact (the beam's self-weight is deducted from its resistance either way)."}
  time_step_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.5, default: 0.1, description: "Time step as a fraction of the central-difference limit 2 / omega_max."}
  max_time: {type: number, exclusiveMinimum: 0, default: 0.5, description: "Longest simulated time, s; a run that has not rebounded by then is an error."}
  output_interval: {type: number, exclusiveMinimum: 0, default: 1.0e-5, description: "Interval of the recorded histories, s."}
