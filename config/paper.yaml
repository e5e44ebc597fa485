# The finer study: give it with `--configfile config/paper.yaml` (it replaces the default
# study's lists). Three spacings down to 12.5 mm (8,500 particles in the quarter model) and a
# longer record; about 2 hours on 2 cores, or one node per run on a cluster (README, SLURM).
study:
  name: "Fujikake et al. (2009) drop-weight tests, fine resolution"
  specimens: [S1616, S1322]
  drop_heights: [0.15, 0.3, 0.6, 1.2]
  spacings: [0.025, 0.01875, 0.0125]
  end_time: 0.06
  output_interval: 1.0e-4
  residual_window: 0.015
  snapshots: [0.005, 0.01, 0.02]
results_dir: results/paper
