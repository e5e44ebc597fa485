# The validation study's 7.14 mm rung (14 particles over the 100 mm depth) to 24 ms, past the
# peak of every series: the convergence of the peak deflection from 10 mm (the validation
# study's finest rung) at a third of `make validation-fine`'s cost; no residual (the records
# end before the beams come to rest). Give it on top of the validation config,
# `make validation-peaks`, i.e. `snakemake --profile workflow/profiles/default --configfile
# config/config.yaml config/validation.yaml config/validation_peaks.yaml --config threads=1`.
# The four runs of docs/validation.md ("7.14 mm with today's defaults") ended at 12 / 14 / 18 /
# 24 ms; their peaks are the same runs' up to those times. About 40 minutes per run on one core.
study:
  name: "Validation, peaks at 7.14 mm: Chalmers 2018 drop-weight beams, first drops"
  spacings: [0.00714]
  end_time: 0.024
results_dir: results/validation_peaks
