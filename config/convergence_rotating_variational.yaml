# The 1.2 m ladder with the rotating crack frame (config/convergence_rotating.yaml) and the
# variational hourglass control: the Fujikake half of the decision rule of 2026-12-25
# (docs/validation.md, "The rotating frame with the variational hourglass control"). Give it on
# top of both: `make convergence-rotating-variational`, i.e. `snakemake --profile
# workflow/profiles/default --configfile config/config.yaml config/convergence.yaml
# config/convergence_rotating.yaml config/convergence_rotating_variational.yaml --config
# threads=1`. The variational form costs about 40 % more per step than the default one.
study:
  name: "Resolution ladder with rotating cracks and the variational hourglass control, 1.2 m (S1616, S1322)"
  solver: {hourglass_form: variational}
results_dir: results/convergence_rotating_variational
