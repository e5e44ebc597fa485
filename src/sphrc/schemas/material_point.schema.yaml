$schema: "https://json-schema.org/draft/2020-12/schema"
title: sphrc material-point path
description: One material point driven through a sequence of strain-path segments (SI units).
type: object
additionalProperties: false
required: [material, path]
properties:
  material:
    type: object
    description: A material exactly as in a case file (see case.schema.yaml, key material).
  spacing:
    type: number
    exclusiveMinimum: 0
    default: 0.01
    description: Crack band width h (the particle spacing it stands for), m.
  path:
    type: array
    minItems: 1
    description: Segments applied one after another.
    items:
      type: object
      additionalProperties: false
      required: [kind, steps]
      properties:
        kind:
          type: string
          enum: [uniaxial, hydrostatic, general]
          description: "uniaxial: uniaxial stress along axis; hydrostatic: equal normal strains; general: prescribed velocity gradient L."
        axis: {type: string, enum: [xx, yy, zz], default: xx, description: "uniaxial: loading axis."}
        strain: {type: number, description: "uniaxial: axial strain reached; hydrostatic: volumetric strain reached (negative: compression)."}
        rate: {type: number, exclusiveMinimum: 0, default: 1.0e-5, description: "uniaxial / hydrostatic: strain rate magnitude, 1/s."}
        L:
          type: array
          description: "general: 3 x 3 velocity gradient, 1/s."
          items: {type: array, items: {type: number}, minItems: 3, maxItems: 3}
          minItems: 3
          maxItems: 3
        duration: {type: number, exclusiveMinimum: 0, description: "general: segment duration, s."}
        stress_free:
          type: array
          items: {type: string, enum: [xx, yy, zz, xy, xz, yz]}
          default: []
          description: "general: components held at zero stress (their strain rates are solved for)."
        held_stress:
          type: object
          additionalProperties: false
          default: {}
          description: "general: stress (Pa) at which some of the stress_free components are held instead of zero, e.g. a confining pressure {yy: -5.0e6, zz: -5.0e6}."
          properties: {xx: {type: number}, yy: {type: number}, zz: {type: number}, xy: {type: number}, xz: {type: number}, yz: {type: number}}
        steps: {type: integer, minimum: 1, description: "Number of increments."}
