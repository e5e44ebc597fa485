# Fujikake, Li & Soeun (2009), specimen S1616. Sources: `provenance` below.
name: S1616
length: 1.7
span: 1.4
depth: 0.25
width: 0.15
concrete: concrete
end_cover: 0.025
longitudinal_bars:
  - {face: top, count: 2, size: D16, axis_depth: 0.04, side_axis: 0.04}
  - {face: bottom, count: 2, size: D16, axis_depth: 0.04, side_axis: 0.04}
stirrups: {size: D10, spacing: 0.075, axis_cover: 0.027}
supports: {radius: 0.025, uplift_restraint: true, friction: 0.0}
striker: {mass: 400.0, tip_radius: 0.09}
provenance:
  length, span, depth, width: "paper section 4 (1700 mm long, 1400 mm span, 250 mm deep, 150 mm wide)"
  longitudinal_bars sizes and counts: "paper Table 1 (2-D16 top, 2-D16 bottom)"
  longitudinal_bars axis_depth, side_axis: "UNVERIFIED: bars at about 40 mm from the faces (model-assumptions §6)"
  stirrups: "UNVERIFIED: D10 at 75 mm (model-assumptions §6); axis cover ASSUMED: the hoop tied around the D16 (15.9 mm) bars at 40 mm, 40 - (15.9 + 9.53) / 2 = 27.3 mm, rounded down to 27 mm"
  end_cover: "ASSUMED: 25 mm"
  supports: "UNVERIFIED: supports allow rotation and restrain uplift (model-assumptions §6); cylinder radius 25 mm and zero friction ASSUMED"
  striker.mass: "paper section 4 (400 kg)"
  striker.tip_radius: "UNVERIFIED: hemispherical tip of 90 mm radius (model-assumptions §6)"
