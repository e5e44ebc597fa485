"""One run's histories on the study's time grid, and its peaks, residual and impulse."""

import sys

import xarray as xr

from sphrc.output import provenance, write_netcdf
from sphrc.study import postprocess_run

sys.stderr = open(snakemake.log[0], "w")
p = snakemake.params
with xr.open_dataset(snakemake.input[0]) as run:
    ds = postprocess_run(run, p.end, p.interval, p.residual_window, p.measurement)
    config = run.attrs["config"]
settings = {"end_time": p.end, "output_interval": p.interval, "residual_window": p.residual_window,
            "measurement": dict(p.measurement)}
ds.attrs.update(provenance(settings, title=f"sphrc measurements of {snakemake.input[0]}", run_config=config))
write_netcdf(ds, snakemake.output[0])
