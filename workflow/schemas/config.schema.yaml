$schema: "https://json-schema.org/draft/2020-12/schema"
title: sphrc study configuration
description: >-
  The drop-weight study (specimens x drop heights x particle spacings), where the experiment's
  values are, the verification cases, and what each job asks for. Lists replace the defaults
  when a second file is given with --configfile; mappings are merged key by key.
type: object
additionalProperties: false
required: [study]
properties:
  study:
    type: object
    description: The runs of the drop-weight study; every specimen runs at every drop height and spacing.
    additionalProperties: false
    required: [specimens, drop_heights, spacings]
    properties:
      name: {type: string, default: sphrc study, description: "Title of the study in the figures and the summary."}
      specimens:
        type: array
        description: "Specimen names; each is the file {specimen_dir}/{name}.yaml."
        minItems: 1
        uniqueItems: true
        items: {type: string, pattern: "^[A-Za-z0-9_-]+$", description: "Specimen name (letters, digits, _ and -)."}
      drop_heights:
        type: array
        description: "Drop heights H of the striker, m (impact speed sqrt(2 g H))."
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, maximum: 20, description: "Drop height, m."}
      spacings:
        type: array
        description: "Particle spacings dx, m; several give the resolution-convergence figure."
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "Particle spacing, m."}
      model:
        type: string
        enum: [quarter, half, full]
        default: quarter
        description: "Modelled part of the beam (symmetry planes x = 0 and y = 0 for quarter)."
      impact_speed:
        type: string
        enum: [free_fall, measured]
        default: free_fall
        description: "Striker speed at impact: free_fall sqrt(2 g H), or measured (the impact_speed row of the experiments' measurements for the specimen and drop height)."
      measurement:
        type: object
        default: {}
        description: "How the experiment measured; the study's deflection and force histories, peaks and residuals are taken the same way."
        additionalProperties: false
        properties:
          deflection:
            type: string
            enum: [bottom_face, mid_height_relative_to_support]
            default: bottom_face
            description: "bottom_face: the bottom face at mid-span; mid_height_relative_to_support: the mid-height point at mid-span less the one above the support (DIC)."
          force:
            type: string
            enum: [contact, weight_deceleration]
            default: contact
            description: "contact: the striker-beam contact force; weight_deceleration: the weight's mass times its deceleration, sampled every frame_interval."
          frame_interval: {type: number, exclusiveMinimum: 0, default: 2.0e-4, description: "Sampling interval of the weight's velocity for force: weight_deceleration, s (a 5000 frame/s camera: 2e-4)."}
      end_time: {type: number, exclusiveMinimum: 0, default: 0.04, description: "Simulated time of every run, s."}
      output_interval: {type: number, exclusiveMinimum: 0, default: 1.0e-4, description: "Interval of the recorded histories and of the study's common time grid, s."}
      residual_window: {type: number, exclusiveMinimum: 0, default: 0.01, description: "The residual displacement is the mean mid-span deflection over this last part of the run, s."}
      snapshots:
        type: array
        items: {type: number, minimum: 0, description: "Snapshot time, s."}
        default: []
        description: "Times at which every run saves its particle fields (the end state is always saved)."
      solver:
        type: object
        default: {}
        description: "Solver settings of every run (cfl, artificial_viscosity, contact_stiffness, ...; see src/sphrc/schemas/case.schema.yaml)."
      reduced:
        type: object
        default: {}
        description: "Options of the 2DOF model run beside every SPH run (mass_factor, crushing_pressure_factor, strain_rate_effect, ...; see src/sphrc/schemas/reduced.schema.yaml)."
  design_chart:
    type: object
    default: {}
    description: "The 2DOF design chart of each specimen: peak deflection and support rotation over drop mass x impact speed."
    additionalProperties: false
    properties:
      mass_range:
        type: array
        items: {type: number, exclusiveMinimum: 0}
        minItems: 2
        maxItems: 2
        default: [0.1, 2.0]
        description: "Smallest and largest drop mass as multiples of the specimen's striker mass."
      speed_range:
        type: array
        items: {type: number, exclusiveMinimum: 0}
        minItems: 2
        maxItems: 2
        default: [1.0, 10.0]
        description: "Smallest and largest impact speed, m/s."
      points:
        type: array
        items: {type: integer, minimum: 2}
        minItems: 2
        maxItems: 2
        default: [60, 60]
        description: "Grid points along mass and speed (their product is the number of 2DOF runs)."
  sensitivity_base: {type: string, description: "A specimen of the study that the others are variants of: draws the change of their peak and residual deflection against it (figures/study/sensitivity). Optional."}
  results_dir: {type: string, default: results, description: "Directory of every output of the study: specimens, cases, runs, study netCDF, figures, report, logs and benchmarks. Give each study its own."}
  specimen_dir: {type: string, default: resources/specimens, description: "Directory of the specimen files."}
  materials_file: {type: string, default: resources/materials.yaml, description: "Materials file (materials + provenance) the specimens name."}
  experiments:
    type: object
    default: {}
    description: Measured values the figures and the summary compare with (see resources/experiments/README.md).
    additionalProperties: false
    properties:
      measurements: {type: string, default: resources/experiments/measurements.csv, description: "Tidy table of measured values (specimen, drop_height, quantity, value, unit, source)."}
      published_models: {type: string, description: "Tidy table of published model predictions (specimen, drop_height, model, quantity, value, unit, source), shown beside the measured values; optional."}
      histories: {type: string, default: resources/experiments/histories.csv, description: "Digitised measured histories (specimen, drop_height, quantity, time_ms, value, unit, source), overlaid on the figures."}
  verification:
    type: object
    default: {}
    description: Verification cases against analytic answers, run beside the study.
    additionalProperties: false
    properties:
      enabled:
        type: boolean
        default: true
        description: "false: no verification cases in this study. A second config file cannot remove the default's cases with 'cases: {}' (mappings are merged key by key), so the study configs switch them off here."
      cases:
        type: object
        default: {}
        description: Case name -> case YAML file (see src/sphrc/schemas/case.schema.yaml).
        additionalProperties: {type: string, description: "Path of the case file, relative to the working directory."}
      spacings:
        type: array
        default: [5.0e-3]
        minItems: 1
        description: Particle spacings dx (m); every verification case runs at each, overriding geometry.spacing.
        items: {type: number, exclusiveMinimum: 0, description: "Particle spacing, m."}
  threads:
    type: integer
    minimum: 1
    default: 2
    description: Threads per simulation job (numba.set_num_threads); Snakemake scales it down to the cores it has.
  throughput:
    type: number
    exclusiveMinimum: 0
    default: 4.0e+5
    description: "Particle-steps per second of one simulation job, for its runtime request (measured about 8e5 on 2 cores; half that leaves a margin)."
  checkpoint_minutes:
    type: number
    exclusiveMinimum: 0
    default: 10
    description: "Wall-clock minutes between checkpoints of a simulation job; a re-submitted job resumes from its latest checkpoint."
