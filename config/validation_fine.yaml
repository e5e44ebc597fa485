# The validation study's finer rungs (10 and 7.14 mm, 10 and 14 particles over the 100 mm depth),
# for the convergence check between the two finest spacings: give it on top of the validation
# config, `make validation-fine`, i.e. `snakemake --profile workflow/profiles/default --configfile
# config/config.yaml config/validation.yaml config/validation_fine.yaml`. Same parameters as the
# validation study; the 7.14 mm runs take about 45 minutes each on one core, the whole study
# took 1 h 36 min on 2 cores with other work beside it (docs/validation.md).
study:
  name: "Validation, fine rungs: Chalmers 2018 drop-weight beams, first drops"
  spacings: [0.01, 0.00714]
results_dir: results/validation_fine
