$schema: "https://json-schema.org/draft/2020-12/schema"
title: sphrc RC beam specimen
description: "A simply supported RC beam for the drop-weight test. Coordinates: x along the beam from mid-span, y across the width from the mid-plane, z up from the bottom face. SI units."
type: object
additionalProperties: false
required: [name, length, span, depth, width, longitudinal_bars, supports, striker]
properties:
  name: {type: string, description: "Specimen name, e.g. S1616."}
  length: {type: number, exclusiveMinimum: 0, description: "Overall beam length, m."}
  span: {type: number, exclusiveMinimum: 0, description: "Clear span between the support axes, m."}
  depth: {type: number, exclusiveMinimum: 0, description: "Section depth, m."}
  width: {type: number, exclusiveMinimum: 0, description: "Section width, m."}
  concrete: {type: string, default: concrete, description: "Name of the concrete in the materials file."}
  bond: {type: string, description: "Name of the bar-concrete bond law in the materials file's bond_laws (default: the file's bond)."}
  end_cover:
    type: number
    minimum: 0
    default: 0.025
    description: "Distance from each beam end to the ends of the longitudinal bars, m."
  longitudinal_bars:
    type: array
    minItems: 1
    description: Layers of longitudinal bars.
    items:
      type: object
      additionalProperties: false
      required: [face, count, axis_depth]
      properties:
        face: {type: string, enum: [top, bottom], description: "Face the layer is near."}
        count: {type: integer, minimum: 1, description: "Number of bars in the layer."}
        size: {type: string, description: "JIS bar size (the names in src/sphrc/rebar.py); or give diameter."}
        diameter: {type: number, exclusiveMinimum: 0, description: "Nominal diameter of a round bar, m (area pi d^2 / 4); or give size."}
        material: {type: string, description: "Steel in the materials file (default: the bar size; required with diameter)."}
        axis_depth: {type: number, exclusiveMinimum: 0, description: "Distance of the bar axes from that face, m."}
        side_axis: {type: number, exclusiveMinimum: 0, description: "Distance of the outer bar axes from the side faces, m (default: axis_depth)."}
  stirrups:
    type: object
    additionalProperties: false
    required: [spacing]
    description: "Closed rectangular hoops normal to the beam axis; without this key the beam has no stirrups."
    properties:
      size: {type: string, description: "JIS bar size (the names in src/sphrc/rebar.py); or give diameter."}
      diameter: {type: number, exclusiveMinimum: 0, description: "Nominal diameter of a round bar, m; or give size."}
      material: {type: string, description: "Steel in the materials file (default: the bar size; required with diameter)."}
      spacing: {type: number, exclusiveMinimum: 0, description: "Centre-to-centre spacing along the beam, m."}
      axis_cover: {type: number, exclusiveMinimum: 0, default: 0.03, description: "Distance of the hoop axis from the faces, m."}
      first: {type: number, minimum: 0, description: "x of the first hoop from mid-span, m (default: half a spacing)."}
  supports:
    type: object
    additionalProperties: false
    description: Rigid roller supports at x = +-span/2 under the beam.
    properties:
      radius: {type: number, exclusiveMinimum: 0, default: 0.025, description: "Radius of the rigid support cylinders, m."}
      uplift_restraint: {type: boolean, default: true, description: "A second cylinder on the top face holds the beam down. With face contact it keeps a play of twice the height of the support crest over its nearest face points (0.4 mm at dx = 25 mm, 0.06 mm at 10 mm), so that the two rollers do not squeeze a beam end sliding over them (impact._place)."}
      friction: {type: number, minimum: 0, default: 0.0, description: "Coulomb friction coefficient of the supports."}
  striker:
    type: object
    additionalProperties: false
    required: [mass, tip_radius]
    description: "The drop weight, a rigid cylinder with a rounded tip: a hemisphere (no diameter) or a spherical cap of the cylinder's diameter."
    properties:
      mass: {type: number, exclusiveMinimum: 0, description: "Mass of the whole striker, kg."}
      tip_radius: {type: number, exclusiveMinimum: 0, description: "Radius of the rounded tip, m."}
      diameter: {type: number, exclusiveMinimum: 0, description: "Diameter of the cylinder, m; at most 2 tip_radius (default: 2 tip_radius, a hemispherical tip)."}
  provenance:
    type: object
    default: {}
    description: "Source of each value (key path -> text); values not verified against the test report are marked UNVERIFIED."
    additionalProperties: {type: string}
