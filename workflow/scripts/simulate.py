"""One SPH run through the package's command line, with the job's thread count."""

import sys

import numba

from sphrc.cli import main

numba.set_num_threads(snakemake.threads)
with open(snakemake.log[0], "w") as log:
    sys.stderr = log
    code = main(["run", snakemake.input[0], "-o", snakemake.output[0]])
sys.exit(code)
