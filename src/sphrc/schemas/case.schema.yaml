$schema: "https://json-schema.org/draft/2020-12/schema"
title: sphrc case
description: One SPH run. Units are SI (m, kg, s, Pa) throughout.
type: object
additionalProperties: false
required: [geometry, material, time]
properties:
  name:
    type: string
    default: case
    description: Short name of the case, written to the output's attributes.
  description:
    type: string
    default: ""
    description: Free text describing the case.
  geometry:
    type: object
    description: The body, a box filled with a cubic particle lattice.
    additionalProperties: false
    required: [lower, upper, spacing]
    properties:
      lower:
        type: array
        items: {type: number}
        minItems: 3
        maxItems: 3
        description: Lower corner of the box (x, y, z), m.
      upper:
        type: array
        items: {type: number}
        minItems: 3
        maxItems: 3
        description: Upper corner of the box (x, y, z), m; each edge a whole number of spacings.
      spacing:
        type: number
        exclusiveMinimum: 0
        description: Particle spacing dx, m.
  material:
    type: object
    description: Material of the body. Keys not used by the chosen model are rejected.
    additionalProperties: false
    properties:
      model:
        type: string
        enum: [elastic, steel, concrete]
        default: elastic
        description: "Constitutive model: elastic, steel (von Mises, linear hardening) or concrete (Drucker-Prager + plane cap + orthotropic damage)."
      density:
        type: number
        exclusiveMinimum: 0
        description: Mass density rho, kg/m^3 (concrete default 2400).
      youngs_modulus:
        type: number
        exclusiveMinimum: 0
        description: Young's modulus E, Pa (concrete default 4700 sqrt(f'c / MPa) MPa).
      poisson_ratio:
        type: number
        exclusiveMinimum: -1
        exclusiveMaximum: 0.5
        description: Poisson ratio nu, -1 < nu < 0.5 (concrete default 0.2).
      yield_strength:
        type: number
        exclusiveMinimum: 0
        description: "Steel: static yield strength f_y, Pa."
      hardening_modulus:
        type: number
        minimum: 0
        description: "Steel: linear isotropic hardening modulus H (d sigma_y / d eps_p), Pa."
      fracture_strain:
        type: number
        exclusiveMinimum: 0
        description: "Steel: equivalent plastic strain at which the steel stops carrying stress."
      compressive_strength:
        type: number
        exclusiveMinimum: 0
        description: "Concrete: uniaxial compressive strength f'c, Pa."
      tensile_strength:
        type: number
        exclusiveMinimum: 0
        description: "Concrete: uniaxial tensile strength f_t, Pa (default 0.33 sqrt(f'c / MPa) MPa); must be below f'c."
      fracture_energy:
        type: number
        exclusiveMinimum: 0
        description: "Concrete: fracture energy G_f, N/m (default 120); sets the crack-band softening."
      dp_calibration:
        type: string
        enum: [biaxial, tension]
        description: "Concrete: Drucker-Prager alpha, k from f'c and the biaxial strength (biaxial, default; tension then by the damage cut-off) or from f'c and f_t (tension)."
      biaxial_strength_ratio:
        type: number
        exclusiveMinimum: 1
        description: "Concrete: equibiaxial compressive strength / f'c for the biaxial calibration (default 1.16)."
      cap_strain_scale:
        type: number
        exclusiveMinimum: 0
        description: "Concrete: scale c on ev_p in the cap hardening h' / (1 + exp(c ev_p)) (default 1, as printed)."
      rate_effects:
        type: object
        additionalProperties: false
        description: Strain-rate dynamic increase factors (paper eqs. 14-16), each on by default.
        properties:
          compression: {type: boolean, description: "Concrete: CDIF (eq. 14) on f'c and the cap."}
          tension: {type: boolean, description: "Concrete: TDIF (eq. 15) on f_t."}
          yield: {type: boolean, description: "Steel: SDIF (eq. 16, Malvar & Crawford) on f_y."}
  symmetry:
    type: object
    description: Symmetry planes, each normal to an axis and lying on a face of the box.
    additionalProperties: false
    default: {}
    properties:
      x: {type: [number, "null"], default: null, description: "Position of the plane x = const, m (null: none)."}
      y: {type: [number, "null"], default: null, description: "Position of the plane y = const, m (null: none)."}
      z: {type: [number, "null"], default: null, description: "Position of the plane z = const, m (null: none)."}
  initial_velocity:
    type: array
    items: {type: number}
    minItems: 3
    maxItems: 3
    default: [0.0, 0.0, 0.0]
    description: Uniform initial velocity of the body (vx, vy, vz), m/s.
  gravity:
    type: array
    items: {type: number}
    minItems: 3
    maxItems: 3
    default: [0.0, 0.0, 0.0]
    description: Gravitational acceleration (gx, gy, gz), m/s^2.
  fixed:
    type: array
    default: []
    description: Boxes whose particles move with a prescribed velocity (clamps, supports).
    items:
      type: object
      additionalProperties: false
      required: [lower, upper]
      properties:
        lower: {type: array, items: {type: number}, minItems: 3, maxItems: 3, description: "Lower corner, m."}
        upper: {type: array, items: {type: number}, minItems: 3, maxItems: 3, description: "Upper corner, m."}
        velocity:
          type: array
          items: {type: [number, "null"]}
          minItems: 3
          maxItems: 3
          default: [0.0, 0.0, 0.0]
          description: "Prescribed velocity (vx, vy, vz) of the particles in the box, m/s; null leaves a component free (a roller)."
  walls:
    type: array
    default: []
    description: Rigid planes the body may strike (penalty contact).
    items:
      type: object
      additionalProperties: false
      required: [point, normal]
      properties:
        name: {type: string, default: wall, description: "Name used in the output."}
        point: {type: array, items: {type: number}, minItems: 3, maxItems: 3, description: "A point on the plane, m."}
        normal: {type: array, items: {type: number}, minItems: 3, maxItems: 3, description: "Normal pointing towards the body (normalised on use)."}
  spheres:
    type: array
    default: []
    description: Moving rigid spheres (an impactor) with penalty contact, under gravity and the contact reaction.
    items:
      type: object
      additionalProperties: false
      required: [center, radius, mass]
      properties:
        name: {type: string, default: sphere, description: "Name used in the output."}
        center: {type: array, items: {type: number}, minItems: 3, maxItems: 3, description: "Initial centre, m."}
        radius: {type: number, exclusiveMinimum: 0, description: "Radius, m."}
        mass: {type: number, exclusiveMinimum: 0, description: "Mass of the modelled part of the sphere (a quarter in a quarter model), kg."}
        velocity: {type: array, items: {type: number}, minItems: 3, maxItems: 3, default: [0.0, 0.0, 0.0], description: "Initial velocity, m/s."}
  probes:
    type: object
    default: {}
    description: Named points whose nearest particle's displacement and velocity are recorded.
    additionalProperties:
      type: array
      items: {type: number}
      minItems: 3
      maxItems: 3
  solver:
    type: object
    default: {}
    description: Numerical parameters.
    additionalProperties: false
    properties:
      smoothing_length_ratio:
        type: number
        default: 1.2
        minimum: 1.0
        maximum: 2.0
        description: h / dx. 1.2 gives a partition of unity within 1e-3 on a cubic lattice (56 neighbours).
      cfl:
        type: number
        default: 0.3
        exclusiveMinimum: 0
        maximum: 1.0
        description: Courant number in dt = CFL min h / (c + |v|).
      gradient_correction:
        type: string
        enum: [quadratic, linear]
        default: quadratic
        description: "Gradient weights: quadratic (least-squares fit exact for bending fields, also at free surfaces) or linear (Bonet-Lok kernel-gradient correction)."
      hourglass_coefficient:
        type: number
        default: 0.0
        minimum: 0
        description: "Ganzenmueller (2015) hourglass-control coefficient alpha (0: off). Only with gradient_correction: linear, which needs it (about 10); with quadratic weights it is not needed and destabilises the run, so it must be 0."
      contact_stiffness:
        type: number
        default: 1.0
        exclusiveMinimum: 0
        description: Penalty factor kappa, contact stiffness k = kappa E dx per particle.
      artificial_viscosity:
        type: object
        default: {}
        additionalProperties: false
        description: Monaghan artificial viscosity (Liu & Liu 2003, ch. 4).
        properties:
          alpha: {type: number, minimum: 0, default: 1.0, description: "Linear (bulk) coefficient."}
          beta: {type: number, minimum: 0, default: 2.0, description: "Quadratic (von Neumann-Richtmyer) coefficient."}
  time:
    type: object
    description: Simulated time span and output.
    additionalProperties: false
    required: [end]
    properties:
      end: {type: number, exclusiveMinimum: 0, description: "End time, s."}
      output_interval:
        type: number
        exclusiveMinimum: 0
        default: 1.0e-5
        description: Interval between recorded history samples, s.
