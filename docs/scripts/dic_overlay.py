"""Deflection histories of Chalmers runs against the DIC points and the measured mean peak of
their series: one panel per run file (postprocessed files, whose midspan_displacement is the
DIC-like deflection of ``study.measurement``). Run from the repository root:
`python docs/scripts/dic_overlay.py FIGURE.png POSTPROCESSED.nc [POSTPROCESSED.nc ...]`."""

import sys

import matplotlib
import xarray as xr
import yaml

from sphrc.study import load_histories, load_measurements, measured

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DATA = "resources/experiments/chalmers-2018/"


def main(figure, paths):
    dic = load_histories(DATA + "dic_histories.csv")
    tests = load_measurements(DATA + "measurements.csv")
    fig, axes = plt.subplots(1, len(paths), figsize=(4.2 * len(paths), 3.4), squeeze=False)
    for a, path in zip(axes[0], paths):
        ds = xr.open_dataset(path)
        spec, height = ds.attrs["specimen"], float(ds.attrs["drop_height_m"])
        run = yaml.safe_load(ds.attrs["run_config"])
        with open(run["materials"]) as f:  # a path from the repository root
            frame = yaml.safe_load(f)["materials"]["concrete"].get("crack_frame", "fixed")
        form = (run.get("solver") or {}).get("hourglass_form", "ganzenmueller")
        a.plot(1e3 * ds.time, 1e3 * ds.midspan_displacement, "C0",
               label=f"SPH, {1e3 * ds.attrs['spacing_m']:g} mm, {frame} crack frame,\n{form} hourglass control")
        sel = dic[(dic.specimen == spec) & (dic.drop_height.astype(float) == height)]
        a.plot(1e3 * sel.time, 1e3 * sel.si_value, "ks", ms=4, label="test, DIC (one beam)")
        peak, _ = measured(tests, spec, height, "peak_midspan_displacement")
        a.axhline(1e3 * peak, color="k", lw=0.8, ls="--", label="test, mean peak of the series")
        a.set(title=f"{spec}, {height:g} m", xlabel="time after contact (ms)", ylabel="deflection (mm)")
        a.grid(alpha=0.3)
        a.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(figure, dpi=130)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
