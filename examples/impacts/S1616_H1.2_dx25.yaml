# S1616 struck from 1.2 m, quarter model at the coarse (CI) resolution. Paths are relative to
# this file's directory.
name: S1616-H1.2-dx25
specimen: ../../resources/specimens/S1616.yaml
materials: ../../resources/materials.yaml
drop_height: 1.2
model: quarter
spacing: 0.025
snapshots: [0.005, 0.01, 0.02]
time: {end: 0.03, output_interval: 1.0e-4}
