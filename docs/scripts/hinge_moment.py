"""The mid-span moment of the Chalmers runs against the section's capacity (docs/validation.md,
"Why the beams are too soft: the moment at mid-span").

    python docs/scripts/hinge_moment.py FIGURE SPECIMEN MATERIALS [measured=MM] LABEL=RUN.nc [...]

Each RUN.nc is a run file of this version (it records ``section_bending_moment``); LABEL names
it in the legend; ``measured`` draws the tests' mean peak deflection (mm). SPECIMEN and MATERIALS give the fibre section analysis: its static M_y and
M_u, and M_u with the materials' dynamic increase factors at the strain rates of the runs
(bars 1-10 / s, concrete 0.3-3 / s: the band). Printed per run: the peak, the mean moment from
1.5 ms to the peak and the hinge work to the peak, the integral of M d(4 w / L)."""

import sys

import matplotlib
import numpy as np
import xarray as xr

from sphrc.config import load_yaml
from sphrc.dif import compression_dif, steel_dif
from sphrc.section import specimen_section
from sphrc.specimen import load_specimen

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def dynamic_capacity(spec, materials, steel_rate, concrete_rate):
    """M_u of the fibre section with f_y and f'c raised by the steel and concrete DIFs."""
    section = specimen_section(spec, materials)
    section.fc *= float(compression_dif(concrete_rate, section.fc / 1e6))
    for layer in section.layers:
        layer.fy *= float(steel_dif(steel_rate, layer.fy))
    return section.capacities()["M_u"]


def hinge_numbers(ds, span):
    """Peak deflection (DIC-like), its time, the mean mid-span moment from 1.5 ms to it and the
    hinge work to it."""
    t, w = ds.time.values, ds.midspan_deflection_mid_height.values
    m = ds.section_bending_moment.sel(section="midspan").values
    k = int(w.argmax())
    window = (t > 1.5e-3) & (t <= t[k])
    work = np.trapezoid(m[: k + 1], 4 * w[: k + 1] / span)
    return w[k], t[k], m[window].mean(), work


def main(figure, specimen, materials, runs, measured=None):
    spec = load_specimen(specimen)
    mats = load_yaml(materials)["materials"]
    static = specimen_section(spec, mats).capacities()
    band = [dynamic_capacity(spec, mats, 1.0, 0.3), dynamic_capacity(spec, mats, 10.0, 3.0)]
    print(f"static M_y {static['M_y']:.0f} N m, M_u {static['M_u']:.0f} N m; "
          f"M_u with the DIFs {band[0]:.0f}-{band[1]:.0f} N m")
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8), constrained_layout=True)
    for k, (label, path) in enumerate(runs):
        with xr.open_dataset(path) as ds:
            peak, t_peak, mean, work = hinge_numbers(ds, spec["span"])
            print(f"{label}: peak {peak * 1e3:.2f} mm at {t_peak * 1e3:.2f} ms, mean moment {mean:.0f} N m "
                  f"({mean / np.mean(band):.2f} of the dynamic M_u), hinge work {work:.1f} J")
            c = f"C{k}"
            ax[0].plot(ds.time * 1e3, ds.section_bending_moment.sel(section="midspan") / 1e3, color=c, lw=0.8,
                       label=f"{label}: mean {mean / 1e3:.2f} kN m")
            ax[1].plot(ds.time * 1e3, ds.midspan_deflection_mid_height * 1e3, color=c, lw=0.9,
                       label=f"{label}: peak {peak * 1e3:.1f} mm, hinge work {work:.0f} J")
    a = ax[0]
    a.axhspan(band[0] / 1e3, band[1] / 1e3, color="0.85", label="M_u with the DIFs (section analysis)")
    a.axhline(static["M_u"] / 1e3, color="0.3", ls="--", lw=0.8, label="M_u static")
    a.axhline(static["M_y"] / 1e3, color="0.3", ls=":", lw=0.8, label="M_y static")
    a.set(xlabel="time (ms)", ylabel="mid-span moment (kN m)", title="bending moment at mid-span")
    a.legend(fontsize=7)
    if measured is not None:
        ax[1].axhline(measured, color="k", ls="--", lw=0.8, label=f"measured mean peak {measured:g} mm")
    ax[1].set(xlabel="time (ms)", ylabel="mid-span deflection, DIC-like (mm)", title="deflection")
    ax[1].legend(fontsize=7)
    fig.savefig(figure, dpi=130)


if __name__ == "__main__":
    pairs = [arg.split("=", 1) for arg in sys.argv[4:]]
    measured = [float(v) for k, v in pairs if k == "measured"]
    main(sys.argv[1], sys.argv[2], sys.argv[3], [(k, v) for k, v in pairs if k != "measured"],
         measured[0] if measured else None)
