"""Damage side views of one specimen's runs (finest spacing, every drop height)."""

import sys

from sphrc.study_plots import plot_damage

sys.stderr = open(snakemake.log[0], "w")
plot_damage(list(snakemake.input), snakemake.output.png, snakemake.output.pdf)
