$schema: "https://json-schema.org/draft/2020-12/schema"
title: sphrc study configuration
description: Which cases run, at which particle spacings, and with what resources.
type: object
additionalProperties: false
required: [cases, spacings]
properties:
  cases:
    type: object
    description: Case name -> case YAML file (see src/sphrc/schemas/case.schema.yaml).
    minProperties: 1
    additionalProperties: {type: string, description: "Path of the case file, relative to the working directory."}
  spacings:
    type: array
    description: Particle spacings dx (m); every case runs at each, overriding geometry.spacing.
    minItems: 1
    items: {type: number, exclusiveMinimum: 0, description: "Particle spacing, m."}
  materials_file:
    type: string
    default: config/materials.yaml
    description: Materials file (materials + provenance) whose material-point responses are drawn.
  threads:
    type: integer
    minimum: 1
    default: 2
    description: Threads per simulation job (numba.set_num_threads).
  mem_mb:
    type: integer
    minimum: 100
    default: 2000
    description: Memory a simulation job asks for, MB.
  runtime:
    type: integer
    minimum: 1
    default: 60
    description: Wall-clock limit a simulation job asks for, minutes.
