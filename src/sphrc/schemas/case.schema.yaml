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
        description: "Steel: linear isotropic hardening modulus H (d sigma_y / d eps_p), Pa; with hardening_curve only the section analysis uses it."
      hardening_curve:
        type: object
        additionalProperties: false
        required: [plastic_strain, stress]
        description: "Steel, optional: the flow stress as a piecewise-linear curve of the equivalent plastic strain, in place of f_y + H eps_p in the plasticity of the bars and steel particles; constant beyond its last point; the strain-rate effect raises it by (SDIF - 1) f_y, as it does f_y. Up to 12 points."
        properties:
          plastic_strain: {type: array, minItems: 1, maxItems: 12, items: {type: number, minimum: 0}, description: "Equivalent plastic strains, starting at 0, increasing."}
          stress: {type: array, minItems: 1, maxItems: 12, items: {type: number, exclusiveMinimum: 0}, description: "Flow stress at each plastic strain, Pa, non-decreasing."}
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
        enum: [biaxial, triaxial, tension]
        description: "Concrete: Drucker-Prager alpha, k from f'c and the biaxial strength (biaxial, default; tension then by the damage cut-off), from f'c and the confined strength sigma_1 = f'c + confinement_factor sigma_3 (triaxial: alpha = 3 (k_R - 1) / (k_R + 2)) or from f'c and f_t (tension)."
      biaxial_strength_ratio:
        type: number
        exclusiveMinimum: 1
        description: "Concrete: equibiaxial compressive strength / f'c for the biaxial calibration (default 1.16)."
      confinement_factor:
        type: number
        exclusiveMinimum: 1
        description: "Concrete: k_R of the confined strength sigma_1 = f'c + k_R sigma_3 for the triaxial calibration (default 4.1, Richart, Brandtzaeg & Brown 1928)."
      cap_hardening:
        enum: [printed, compaction]
        description: "Concrete: hardening of the plane cap: printed (eq. 10, -I1 <= h' / (1 + exp(c ev_p)), bounded by h'; default) or compaction (the crush curve of Holmquist, Johnson & Cook 1993: -I1 <= f'c + 3 H_p max(-ev_p, 0), compaction from the mean pressure f'c / 3, H_p the plastic part of compaction_modulus; cap_height_factor and cap_strain_scale are then not used)."
      compaction_modulus:
        type: number
        exclusiveMinimum: 0
        description: "Concrete, cap_hardening compaction: slope dp/dmu of mean pressure over volumetric strain between crushing and locking, Pa (default 7.92e9 = (800 - 16) MPa / (0.10 - 0.001), Holmquist, Johnson & Cook 1993, 48 MPa concrete; must be below the bulk modulus)."
      cap_height_factor:
        type: number
        exclusiveMinimum: 0
        description: "Concrete: h' / f'c of the plane cap -I1 <= h' / (1 + exp(c ev_p)) (default 2.5, eq. 10b as printed: the cap starts at a mean pressure of 0.42 f'c and limits the equibiaxial strength to 0.63 f'c)."
      cap_strain_scale:
        type: number
        exclusiveMinimum: 0
        description: "Concrete: scale c on ev_p in the cap hardening h' / (1 + exp(c ev_p)) (default 1, as printed)."
      shear_retention:
        type: number
        minimum: 0
        maximum: 1
        description: "Concrete: shear retention factor beta of a crack, the smallest factor on the shear stiffness across it, max(phi_a phi_b, beta) (aggregate interlock; default 0: none)."
      crack_friction:
        type: number
        minimum: 0
        maximum: 2
        description: "Concrete: Coulomb friction coefficient mu of a closed crack: the shear a crack loses to damage, (1 - max(phi_a phi_b, beta)) sigma_eff_ab, is carried back by a stick-slip element up to mu times the compression across the crack and within the Drucker-Prager cone (default 0: none; 0.7 is Eurocode 2's rough interface, EN 1992-1-1 6.2.5)."
      crack_frame:
        enum: [fixed, rotating]
        description: "Concrete: the directions of a particle's cracks. fixed (default): the principal frame of the effective stress when it first cracks, co-rotating with the material; shear across a crack is then degraded (shear_retention, crack_friction). rotating: the principal frame of the effective stress at every step (Rots 1988's rotating crack, coaxial stress and strain), each crack normal following its eigenvector with its own damage; no shear across a crack, so shear_retention and crack_friction must be 0."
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
  reinforcement:
    type: array
    default: []
    description: "Straight bars embedded in the box: 1-D truss members (uniaxial steel) bonded to the box material by the bond law. A bar that ends on a symmetry plane, normal to it, goes on as its mirror image (an oblique one is refused)."
    items:
      type: object
      additionalProperties: false
      required: [start, end, diameter, material]
      properties:
        start: {type: array, items: {type: number}, minItems: 3, maxItems: 3, description: "First end of the bar axis, m."}
        end: {type: array, items: {type: number}, minItems: 3, maxItems: 3, description: "Second end of the bar axis, m."}
        diameter: {type: number, exclusiveMinimum: 0, description: "Bar diameter d, m (area pi d^2 / 4 unless given)."}
        area: {type: number, exclusiveMinimum: 0, description: "Cross-sectional area, m^2 (default pi d^2 / 4)."}
        material: {type: object, description: "Steel material of the bar (keys as in material, model steel)."}
  bond:
    type: object
    default: {}
    additionalProperties: false
    description: "Bond-slip law between reinforcement and concrete (bond.py)."
    properties:
      law: {type: string, enum: [fib2010, elastic], default: fib2010, description: "fib Model Code 2010 bond-slip envelope (6.1.1), or elastic: a stiff linear spring (the perfect-bond limit)."}
      tau_max_factor: {type: number, exclusiveMinimum: 0, default: 2.5, description: "fib2010: tau_max = factor sqrt(f_ck / MPa) MPa (2.5: pull-out failure, good bond, MC2010 Table 6.1-1)."}
      s1: {type: number, exclusiveMinimum: 0, default: 1.0e-3, description: "fib2010: slip at tau_max, m (MC2010 Table 6.1-1: 1.0 mm)."}
      s2: {type: number, exclusiveMinimum: 0, default: 2.0e-3, description: "fib2010: end of the tau_max plateau, m (MC2010 Table 6.1-1: 2.0 mm)."}
      s3: {type: number, exclusiveMinimum: 0, default: 1.0e-2, description: "fib2010: slip where the residual bond stress is reached, m (MC2010: the clear rib spacing; 10 mm ASSUMED)."}
      alpha: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.4, description: "fib2010: exponent of the rising branch (MC2010 Table 6.1-1: 0.4)."}
      tau_f_ratio: {type: number, minimum: 0, maximum: 1, default: 0.4, description: "fib2010: residual bond stress / tau_max (MC2010 Table 6.1-1: 0.4)."}
      initial_slip: {type: number, exclusiveMinimum: 0, default: 1.0e-5, description: "fib2010: slip s0 below which the envelope is linear (its slope is infinite at 0), m; also sets the unloading stiffness."}
      stiffness: {type: number, exclusiveMinimum: 0, default: 1.0, description: "elastic: bond stiffness k = stiffness E_c / d, Pa/m."}
      transverse_stiffness: {type: number, exclusiveMinimum: 0, default: 1.0, description: "Transverse spring of a node, factor on E_c ds, N/m (ASSUMED of the order of the concrete's stiffness)."}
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
        description: "Gradient weights: quadratic (least-squares fit exact for quadratic fields, i.e. for bending, also at free surfaces; default) or linear (Bonet-Lok kernel-gradient correction, 16 % too soft in bending at 4 particles per depth). Both leave the zero-energy modes of nodal integration to the hourglass control."
      hourglass_coefficient:
        type: number
        default: 1.0
        minimum: 0
        description: "Ganzenmueller (2015) hourglass-control coefficient alpha (0: off), its stiffness scaled per particle by max(1 - d, hourglass_damage_floor) in damaged concrete. 1: with quadratic weights every rough mode of a 14 x 6 x 6 block is then 5.2 times stiffer (w^2) than its first bending mode, against 0.46 without control (tests/test_spectrum.py); 2 would give 7.5 but costs a bar rebounding from a wall 1.6 % of its speed at every resolution (test_contact.py)."
      hourglass_form:
        enum: [ganzenmueller, variational]
        default: ganzenmueller
        description: "ganzenmueller: Ganzenmueller's (2015) pair force along x_ij on the error of the linear predictions (not the derivative of an energy; default). variational: the energy sum 1/2 k_ij |e_ij|^2 of the same errors and stiffness, its forces the exact derivative (tlsph._hourglass_stress; an option under test, docs/results.md)."
      hourglass_release_limit:
        type: number
        default: 0.1
        exclusiveMinimum: 0
        description: "Largest net work the hourglass forces may do on the particles, as a fraction of the energy supplied (initial kinetic energy plus positive gravity and boundary work). Forces derived from an energy 1/2 k |e|^2 that is zero at the start can only take energy in (net work <= 0); Ganzenmueller's are not derived from one and gave back up to 5 % at a beam's peak. Beyond the limit the run stops as unstable: the control is feeding the motion (Chalmers Series 4 with the rotating crack frame, 80 % by 40 ms before this check; docs/validation.md)."
      hourglass_damage_floor:
        type: number
        default: 0.25
        minimum: 0
        maximum: 1
        description: "Smallest factor on a damaged particle's hourglass stiffness, max(1 - d, floor). At 0 a fully cracked particle has no hourglass control left and only the artificial viscosity holds it: in S1616 at 1.2 m and 25 mm the viscosity then took 37 % of the input, at 0.25 about 9 % (ASSUMED numerical choice, see docs/method.md)."
      crack_band_factor:
        type: number
        default: 2.0
        exclusiveMinimum: 0
        description: "Crack band width of the concrete's softening law / dx. The nodal integration spreads one crack over about two particle layers (a jump between two layers softens both): in the plain-prism tension test this width dissipates G_f per crack at 15 and 10 mm (tests/test_prism.py)."
      contact_stiffness:
        type: number
        default: 1.0
        exclusiveMinimum: 0
        description: "Penalty factor kappa: a contact pressure kappa E d / dx at penetration d (a stiffness kappa E dx per particle, kappa E A_q / dx per face point)."
      contact_surface:
        type: string
        enum: [particles, faces]
        default: particles
        description: "Where rigid bodies touch the body (contact_points.py). particles: every particle is a contact sphere of radius dx / 2, so a round striker meets the bumps of the top layer and one particle ring carries the load until the tip has sunk about dx^2 / (2 R). faces: quadrature points on the lattice's faces (not on symmetry planes), bilinearly tied to the face layer of particles, so the load spreads over the patch the body touches on the flat face."
      contact_points_per_spacing:
        type: integer
        default: 4
        minimum: 1
        maximum: 16
        description: "Face contact points per particle spacing along each face direction (contact_surface: faces); 4 resolves a contact patch one spacing wide by 16 points."
      artificial_viscosity:
        type: object
        default: {}
        additionalProperties: false
        description: Monaghan artificial viscosity (Liu & Liu 2003, ch. 4), acting on approaching pairs only.
        properties:
          alpha: {type: number, minimum: 0, default: 0.3, description: "Linear coefficient. Its continuum equivalent is a viscosity eta = rho alpha c h / 10 with bulk viscosity 5 eta / 3 (tests/test_viscosity.py); 0.3 at h = 1.2 dx gives the bulk viscosity 0.06 rho c dx that explicit FE codes apply by default (Abaqus b1, LS-DYNA Q2), about 6 % of critical damping in the highest mode: a low-speed impact has no shocks, so the viscosity only damps particle-scale ringing (docs/method.md). The paper's value is 1."}
          beta: {type: number, minimum: 0, default: 2.0, description: "Quadratic (von Neumann-Richtmyer) coefficient, for shocks; at 5-10 m/s it changes nothing measurable (docs/results.md)."}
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
