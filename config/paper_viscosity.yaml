# Sensitivity of the drop-weight response to the artificial viscosity: the default study's
# 1.2 m runs with the paper's Monaghan coefficients alpha = 1, beta = 2 instead of the default
# alpha = 0.3 (the explicit-FE linear bulk viscosity, docs/method.md). Run with
# `snakemake --profile workflow/profiles/default --configfile config/config.yaml config/paper_viscosity.yaml`
# and compare results/paper_viscosity/ with results/.
study:
  name: "Artificial-viscosity sensitivity (the paper's alpha = 1, beta = 2), 1.2 m"
  drop_heights: [1.2]
  solver:
    artificial_viscosity: {alpha: 1.0, beta: 2.0}
results_dir: results/paper_viscosity
verification:
  enabled: false
