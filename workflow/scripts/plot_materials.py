"""Figure of the material-point responses of the configured materials."""

import sys

from sphrc.plots import plot_material_responses

sys.stderr = open(snakemake.log[0], "w")
plot_material_responses(snakemake.input[0], snakemake.output.png, snakemake.output.pdf)
