# Validation against measured drop-weight tests: the Chalmers 2018 beams (four first-drop series,
# resources/experiments/chalmers-2018/), a ladder of three spacings (5, 7 and 10 particles over the
# 100 mm depth), the measured impact speeds. Give it on top of the default config:
# `make validation`, i.e. `snakemake --profile workflow/profiles/default --configfile
# config/config.yaml config/validation.yaml`. Parameters fixed before the comparison (see
# resources/materials_chalmers2018.yaml); about 75 minutes of one core.
study:
  name: "Validation: Chalmers 2018 drop-weight beams, first drops"
  specimens: [Chalmers-10kg, Chalmers-20kg]
  drop_heights: [2.5, 5.0]
  spacings: [0.02, 0.014, 0.01]
  impact_speed: measured
  measurement: {deflection: mid_height_relative_to_support, force: weight_deceleration, frame_interval: 2.0e-4}
  end_time: 0.04
  residual_window: 0.01
results_dir: results/validation
materials_file: resources/materials_chalmers2018.yaml
experiments:
  measurements: resources/experiments/chalmers-2018/measurements.csv
  histories: resources/experiments/chalmers-2018/dic_histories.csv
  published_models: resources/experiments/chalmers-2018/published_models.csv
verification:
  enabled: false
design_chart:
  mass_range: [0.25, 4.0]
  speed_range: [2.0, 12.0]
