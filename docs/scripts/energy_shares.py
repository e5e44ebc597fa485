"""The numbers the decision rules of docs/validation.md read from run files: the peak, the
numerical devices' shares of the input at the peak and at the end, the largest net work of the
hourglass control, the largest kinetic energy from a given time on, and the energy error.

    python docs/scripts/energy_shares.py RUN.nc [RUN.nc ...] [--from 0.025] [--deflection VAR]

The input is the energy supplied: the drop energy (the initial kinetic energy) plus the
positive part of the gravity and boundary work, as in solver.hourglass_release_limit. The peak
is that of ``--deflection``: the DIC-like deflection (mid-height, relative to the support; the
Chalmers tests, the default) or the mid-span displacement (the Fujikake studies).
"""

import argparse

import numpy as np
import xarray as xr


def shares(ds, after, deflection):
    t = ds.time.values
    w = ds[deflection].values
    peak = int(np.nanargmax(w))
    supplied = (ds.attrs["drop_energy_J"] + np.maximum(ds.gravity_work.values, 0.0)
                + np.maximum(ds.boundary_work.values, 0.0))

    def share(name, i):
        return 100 * float(-ds[name].values[i] / supplied[i])

    late = t >= after
    return {
        "status": str(ds.attrs["status"])[:40],
        "end (ms)": 1e3 * t[-1],
        "peak (mm)": 1e3 * w[peak],
        "at (ms)": 1e3 * t[peak],
        "AV peak (%)": share("viscous_work", peak),
        "AV end (%)": share("viscous_work", -1),
        "HG peak (%)": share("hourglass_work", peak),
        "HG end (%)": share("hourglass_work", -1),
        "HG net max (%)": 100 * float(np.max(ds.hourglass_work.values / supplied)),
        "KE max late (%)": 100 * float(np.max(ds.kinetic_energy.values[late] / supplied[late])) if late.any() else np.nan,
        "max speed late (m/s)": float(np.max(ds.max_speed.values[late])) if late.any() else np.nan,
        "open crack end (%)": 100 * float(ds.open_crack_fraction.values[-1]),
        "energy error": float(np.max(np.abs(ds.energy_error.values) / supplied)),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--from", dest="after", type=float, default=0.025, help="start of the late window, s")
    ap.add_argument("--deflection", default="midspan_deflection_mid_height",
                    choices=["midspan_deflection_mid_height", "midspan_displacement"])
    args = ap.parse_args()
    for path in args.runs:
        with xr.open_dataset(path) as ds:
            print(path)
            for key, value in shares(ds, args.after, args.deflection).items():
                print(f"  {key:22s} {value:.4g}" if isinstance(value, float) else f"  {key:22s} {value}")


if __name__ == "__main__":
    main()
