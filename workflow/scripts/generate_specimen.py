"""Particles of one specimen at one spacing, with the layout figure."""

import sys

from sphrc.cli import main

with open(snakemake.log[0], "w") as log:
    sys.stdout = sys.stderr = log
    code = main(["specimen", snakemake.input.specimen, "--materials", snakemake.input.materials,
                 "--spacing", str(snakemake.params.spacing), "--model", snakemake.params.model,
                 "--smoothing-length-ratio", str(snakemake.params.h_ratio),
                 "-o", snakemake.output.particles, "--figure", snakemake.output.png])
sys.exit(code)
