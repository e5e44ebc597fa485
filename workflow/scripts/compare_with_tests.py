"""The study against the measured tests (and published models): table and figure."""

import sys

import xarray as xr

from sphrc.study import load_measurements
from sphrc.study_plots import plot_comparison
from sphrc.validation import comparison_table, load_published, write_comparison

sys.stderr = open(snakemake.log[0], "w")
published = load_published(snakemake.input.published[0]) if snakemake.input.published else None
with xr.open_dataset(snakemake.input.study) as ds, xr.open_dataset(snakemake.input.reduced) as reduced:
    table = comparison_table(ds, load_measurements(snakemake.input.measurements), reduced, published)
write_comparison(table, snakemake.output.md, snakemake.output.csv, snakemake.params.title)
plot_comparison(table, snakemake.output.png, snakemake.output.pdf)
