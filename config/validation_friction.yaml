# The validation study's two finest rungs (10 and 7.14 mm) with Coulomb friction on closed
# cracks (resources/materials_chalmers2018_friction.yaml: mu = 0.7), to 24 ms, past the peak of
# every series: the runs of the 2026-12-18 decision rule for crack friction (docs/validation.md,
# "Why the beams are too soft"), all four series at both rungs. Give it on top of the validation
# config, `make validation-friction`, i.e. `snakemake --profile workflow/profiles/default
# --configfile config/config.yaml config/validation.yaml config/validation_friction.yaml
# --config threads=1`. Run as a whole on 2026-12-21 (code 3117ccb): 1 h 32 min on 2 cores with
# the test suite beside it for half an hour; it did not meet the rule (docs/validation.md).
study:
  name: "Validation with crack friction 0.7: Chalmers 2018 drop-weight beams, first drops"
  spacings: [0.01, 0.00714]
  end_time: 0.024
materials_file: resources/materials_chalmers2018_friction.yaml
results_dir: results/validation_friction
