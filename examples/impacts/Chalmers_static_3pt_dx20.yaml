# Quasi-static three-point bending of the Chalmers beam (the 10 kg specimen's beam and striker
# head as the loading point), displacement control at 0.2 m/s to 45 mm (about 45 beam periods),
# strain-rate effects off, no gravity: the static capacity to compare with the thesis' static
# four-point tests (docs/validation.md). About 5 minutes on one idle core. Paths are relative
# to this file's directory.
name: Chalmers-static-3pt-dx20
specimen: ../../resources/specimens/Chalmers-10kg.yaml
materials: ../../resources/materials_chalmers2018.yaml
loading: displacement_control
loading_velocity: 0.2
rate_effects: false
gap: 0.0
gravity: [0.0, 0.0, 0.0]
spacing: 0.02
snapshots: [0.1, 0.2]
time: {end: 0.225, output_interval: 5.0e-4}
