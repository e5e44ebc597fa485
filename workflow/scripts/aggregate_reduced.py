"""The study's 2DOF measurements in one netCDF: dimensions specimen, drop_height."""

import sys

import xarray as xr

from sphrc.output import provenance, write_netcdf
from sphrc.reduced import aggregate

sys.stderr = open(snakemake.log[0], "w")
ds = aggregate([xr.open_dataset(f) for f in snakemake.input])
ds.attrs.update(provenance(snakemake.config, title="2DOF model of the study's runs"))
write_netcdf(ds, snakemake.output[0])
