# The resolution ladder of the solver issue: S1616 and S1322 from 1.2 m at 25, 18.75, 12.5 and
# 10 mm (quarter model, 30 ms). Give it on top of the default config:
# `snakemake --profile workflow/profiles/default --configfile config/config.yaml config/convergence.yaml`.
# The 25 and 18.75 mm runs take 1-6 minutes each on one core, 12.5 mm about 30 minutes and 10 mm
# 65-70 minutes; the whole ladder 1 h 44 min on 2 cores (2026-12-21; docs/results.md: peaks
# and residuals converge from 12.5 to 10 mm).
study:
  name: "Resolution ladder, 1.2 m (S1616, S1322)"
  drop_heights: [1.2]
  spacings: [0.025, 0.01875, 0.0125, 0.01]
  end_time: 0.03
  residual_window: 0.01
results_dir: results/convergence
verification:
  enabled: false
