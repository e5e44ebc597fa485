"""The 2DOF design chart of one specimen: a sweep over drop mass x impact speed, with the
study's SPH runs and the measured tests marked."""

import sys

import numba
import xarray as xr

from sphrc.config import load_yaml, standard_gravity
from sphrc.output import provenance, write_netcdf
from sphrc.reduced import design_sweep
from sphrc.specimen import load_specimen
from sphrc.study import load_measurements
from sphrc.study_plots import plot_design_chart

sys.stderr = open(snakemake.log[0], "w")
numba.set_num_threads(snakemake.threads)
spec = load_specimen(snakemake.input.specimen)
ds = design_sweep(spec, load_yaml(snakemake.input.materials)["materials"], snakemake.params.options,
                  gravity=standard_gravity(), **snakemake.params.chart)
ds.attrs.update(provenance(snakemake.params.chart, title=f"2DOF design chart of {spec['name']}"))
write_netcdf(ds, snakemake.output.sweep)
with xr.open_dataset(snakemake.input.study) as study:
    plot_design_chart(ds, study.sel(specimen=spec["name"]), load_measurements(snakemake.input.measurements),
                      snakemake.output.png, snakemake.output.pdf)
