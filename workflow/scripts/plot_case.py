"""Figures of one case's runs (all spacings)."""

import sys

from sphrc.plots import plot_impact_case

sys.stderr = open(snakemake.log[0], "w")
plot_impact_case(list(snakemake.input.runs), snakemake.input.case, snakemake.output.png, snakemake.output.pdf)
