# The validation ladder with the rotating crack frame (resources/materials_chalmers2018_rotating.yaml):
# the runs of the 2026-12-22 decision rule for rotating cracks (docs/validation.md, "Rotating
# cracks"), all four series at 10 and 7.14 mm to 24 ms (Series 3 also at 5 mm, given as an
# overlay, see there). Give it on top of the validation config, `make validation-rotating`, i.e.
# `snakemake --profile workflow/profiles/default --configfile config/config.yaml
# config/validation.yaml config/validation_rotating.yaml --config threads=1`.
study:
  name: "Validation with rotating cracks: Chalmers 2018 drop-weight beams, first drops"
  spacings: [0.01, 0.00714]
  end_time: 0.024
materials_file: resources/materials_chalmers2018_rotating.yaml
results_dir: results/validation_rotating
