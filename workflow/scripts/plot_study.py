"""One figure of the study (wildcard ``figure``) from the aggregated netCDF."""

import sys

import xarray as xr

from sphrc import study_plots
from sphrc.study import load_histories, load_measurements

sys.stderr = open(snakemake.log[0], "w")
figure = snakemake.wildcards.figure
out = (snakemake.output.png, snakemake.output.pdf)
with xr.open_dataset(snakemake.input.study) as ds:
    if figure == "displacement_histories":
        study_plots.plot_displacement_histories(ds, load_histories(snakemake.input.histories), *out)
    elif figure == "force_histories":
        study_plots.plot_force_histories(ds, load_histories(snakemake.input.histories), *out)
    elif figure == "moment_histories":
        study_plots.plot_moment_histories(ds, *out)
    elif figure == "peaks":
        with xr.open_dataset(snakemake.input.reduced) as reduced:
            study_plots.plot_peaks(ds, load_measurements(snakemake.input.measurements), *out, reduced=reduced)
    elif figure == "energy_budget":
        study_plots.plot_energy_budget(ds, *out)
    else:
        study_plots.plot_convergence(ds, *out)
