"""One SPH run through the package's command line, with the job's thread count; impact runs
checkpoint every ``params.checkpoint_minutes`` and resume from their latest checkpoint."""

import sys

import numba

from sphrc.cli import main

numba.set_num_threads(snakemake.threads)
args = ["run", snakemake.input[0], "-o", snakemake.output[0]]
if "checkpoint_minutes" in snakemake.params.keys():
    args += ["--checkpoint-minutes", str(snakemake.params.checkpoint_minutes)]
with open(snakemake.log[0], "w") as log:
    sys.stderr = log
    code = main(args)
sys.exit(code)
