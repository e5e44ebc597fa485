"""The summary table (CSV and Markdown) of every run and its 2DOF counterpart against the measured values."""

import sys

import xarray as xr

from sphrc.study import load_measurements, summary_table, write_summary

sys.stderr = open(snakemake.log[0], "w")
with xr.open_dataset(snakemake.input.study) as ds, xr.open_dataset(snakemake.input.reduced) as reduced:
    runs, comparisons = summary_table(ds, load_measurements(snakemake.input.measurements), reduced)
write_summary(runs, comparisons, snakemake.output.csv, snakemake.output.md, snakemake.params.title)
