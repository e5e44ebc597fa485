"""One SPH run through the package's command line, with the job's thread count; impact runs
checkpoint every ``params.checkpoint_minutes`` and resume from their latest checkpoint. A run
that stops as unstable (exit code 3) keeps its file: the history up to the stop, with
``status = "unstable: ..."``, is the job's output, which the study marks as incomplete
(``complete`` = 0 in the summary, NaN after the stop), so that the rest of the study goes on;
its checkpoints are removed as for a complete run."""

import sys

import numba

from sphrc.cli import UNSTABLE, main

numba.set_num_threads(snakemake.threads)
args = ["run", snakemake.input[0], "-o", snakemake.output[0]]
if "checkpoint_minutes" in snakemake.params.keys():
    args += ["--checkpoint-minutes", str(snakemake.params.checkpoint_minutes)]
with open(snakemake.log[0], "w") as log:
    sys.stderr = log
    code = main(args)
if code == UNSTABLE:
    print(f"sphrc: {snakemake.output[0]} stopped as unstable (kept, marked incomplete): see {snakemake.log[0]}",
          file=sys.__stderr__)
    code = 0
sys.exit(code)
