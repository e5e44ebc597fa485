# Reduced study for CI and the test suite (`--configfile config/ci.yaml`, or the ci profile):
# two specimens, two drop heights, the coarse spacing and a short record; a few minutes.
study:
  name: "CI study (reduced resolution and end time)"
  specimens: [S1616, S1322]
  drop_heights: [0.3, 1.2]
  spacings: [0.025]
  end_time: 0.006
  output_interval: 2.0e-4
  residual_window: 0.002
  snapshots: []
results_dir: results/ci
