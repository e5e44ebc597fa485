# Sensitivity variant of resources/specimens/Chalmers-10kg.yaml (config/sensitivity.yaml): the bars with the thesis' multi-linear flow-stress curve (steel bar6_curve) instead of linear hardening from f_0.2.
name: S-bar-curve
length: 1.18
span: 1.0
depth: 0.1
width: 0.1
concrete: concrete
end_cover: 0.02
longitudinal_bars:
- face: top
  count: 2
  diameter: 0.006
  material: bar6_curve
  axis_depth: 0.02267
  side_axis: 0.02
- face: bottom
  count: 2
  diameter: 0.006
  material: bar6_curve
  axis_depth: 0.0228
  side_axis: 0.02
supports:
  radius: 0.02
  uplift_restraint: false
  friction: 0.0
striker:
  mass: 10.0
  tip_radius: 0.2
  diameter: 0.08
provenance:
  length, span, depth, width: 'thesis pp. 76-82: 1180 mm long, 100 x 100 mm, 1000
    mm span (90 mm overhangs, Fig. 6.8)'
  longitudinal_bars: 'thesis pp. 77, 100: four 6 mm bars, one in each corner, design
    cover to bar centre 20 mm; the calculations use d = 77.22 mm (bottom bars measured
    22.0-23.5 mm from the bottom face, mean 22.8 mm) and d'' = 22.67 mm'
  end_cover: 'ASSUMED: 20 mm (not given)'
  stirrups: 'thesis p20 [2]: none (bending failure expected)'
  supports: 'thesis p82: the supports only prevent downward motion (free to lift);
    bearing geometry of the dynamic rig not given: rigid rollers of 20 mm radius without
    friction ASSUMED'
  striker: 'thesis pp. 83, 221-222: solid steel cylinder, 80 mm diameter, rounded
    tip of radius 200 mm (Fig. 6.10), 10 kg'
  variant: 'the bars with the thesis'' multi-linear flow-stress curve (steel bar6_curve of resources/materials_chalmers2018_sensitivity.yaml) instead of linear hardening from f_0.2'
