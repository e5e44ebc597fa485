"""The sensitivity figure: every specimen's change of peak and residual deflection against the base."""

import sys

import xarray as xr

from sphrc.study_plots import plot_sensitivity

sys.stderr = open(snakemake.log[0], "w")
with xr.open_dataset(snakemake.input[0]) as ds:
    plot_sensitivity(ds, snakemake.params.base, snakemake.output.png, snakemake.output.pdf)
