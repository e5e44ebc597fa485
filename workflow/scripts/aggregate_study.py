"""All runs of the study in one netCDF: dimensions specimen, drop_height, spacing, time."""

import sys

import xarray as xr

from sphrc.output import provenance, write_netcdf
from sphrc.study import aggregate

sys.stderr = open(snakemake.log[0], "w")
runs = [xr.open_dataset(f) for f in snakemake.input]
ds = aggregate(runs)
ds.attrs.update(provenance(snakemake.config, title=snakemake.params.study["name"],
                           runs=len(runs), run_versions=",".join(sorted({r.attrs.get("sphrc_version", "?") for r in runs}))))
write_netcdf(ds, snakemake.output[0])
