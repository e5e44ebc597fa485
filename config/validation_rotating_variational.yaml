# The rotating-frame ladder of config/validation_rotating.yaml with the variational hourglass
# control (solver.hourglass_form: variational): the runs of the decision rule of 2026-12-25
# (docs/validation.md, "The rotating frame with the variational hourglass control"), all four
# series at 10 and 7.14 mm to 24 ms. Give it on top of both: `make
# validation-rotating-variational`, i.e. `snakemake --profile workflow/profiles/default
# --configfile config/config.yaml config/validation.yaml config/validation_rotating.yaml
# config/validation_rotating_variational.yaml --config threads=1`. The rule's 5 mm rungs
# (Series 1 and 3) and the 40 ms residual records are overlays on it with `study.spacings`
# and `study.end_time` (docs/validation.md gives the ones run).
study:
  name: "Validation with rotating cracks and the variational hourglass control: Chalmers 2018, first drops"
  solver: {hourglass_form: variational}
results_dir: results/validation_rotating_variational
