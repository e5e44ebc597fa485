# Sensitivity of the drop-weight response to the artificial viscosity: the default study's
# 1.2 m runs with Monaghan alpha = 0.2, beta = 0.4 instead of 1.0 / 2.0 (the default study
# dissipates 27-66 % of the input energy through the viscosity). Run with
# `snakemake --profile workflow/profiles/default --configfile config/config.yaml config/low_viscosity.yaml`
# and compare results/low_viscosity/ with results/ (README, First study results).
study:
  name: "Artificial-viscosity sensitivity (alpha = 0.2, beta = 0.4), 1.2 m"
  drop_heights: [1.2]
  solver:
    artificial_viscosity: {alpha: 0.2, beta: 0.4}
results_dir: results/low_viscosity
verification:
  enabled: false
