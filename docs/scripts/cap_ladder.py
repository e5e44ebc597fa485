"""The 1.2 m resolution ladder with the printed and the compaction cap: mid-span deflection
histories, and the peak, the weight's sink into the beam and the largest plastic compaction
against the spacing (docs/results.md, "A cap that compacts").

    python docs/scripts/cap_ladder.py FIGURE LABEL=RUN.nc [LABEL=RUN.nc ...]

Each RUN.nc is a run file (`sphrc run` or the workflow's results/runs/); LABEL names its cap
(for example printed or compaction). The specimen and the spacing come from the file."""

import sys
from collections import defaultdict

import matplotlib
import numpy as np
import xarray as xr

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def ladder_point(ds):
    """(time, mid-span deflection, peak, sink, largest compaction) of one run; the sink is the
    weight's travel since first contact less the bottom face's deflection, both at the peak."""
    t, d = ds.time.values, ds.midspan_displacement.values
    k = int(d.argmax())
    first = int(np.argmax(np.abs(ds.impact_force.values) > 0))
    travel = abs(float(ds.striker_displacement[k] - ds.striker_displacement[first]))
    return t, d, d[k], travel - d[k], -float(ds.min_volumetric_plastic_strain[k])


def main(figure, runs):
    table = defaultdict(list)  # specimen -> [(label, spacing, point)]
    for arg in runs:
        label, path = arg.split("=", 1)
        with xr.open_dataset(path) as ds:
            table[ds.attrs["specimen"]].append((label, float(ds.attrs["spacing_m"]), ladder_point(ds)))
    labels = sorted({label for rows in table.values() for label, _, _ in rows})
    styles = dict(zip(labels, ("-", "--", ":", "-.")))
    fig, axes = plt.subplots(len(table), 2, figsize=(11, 4 * len(table)), squeeze=False)
    print("| specimen | cap | dx (mm) | peak (mm) | change | sink at the peak (mm) | largest compaction (%) |")
    print("|---|---|---|---|---|---|---|")
    for row, (specimen, rows) in zip(axes, sorted(table.items())):
        spacings = sorted({dx for _, dx, _ in rows}, reverse=True)
        colours = dict(zip(spacings, plt.cm.viridis(np.linspace(0, 0.85, len(spacings)))))
        for label in labels:
            mine = sorted((r for r in rows if r[0] == label), key=lambda r: -r[1])
            previous = None
            for _, dx, (t, d, peak, sink, compaction) in mine:
                row[0].plot(1e3 * t, 1e3 * d, styles[label], color=colours[dx], lw=1.2,
                            label=f"{label}, {1e3 * dx:g} mm")
                change = f"{100 * (peak / previous - 1):+.1f} %" if previous else ""
                print(f"| {specimen} | {label} | {1e3 * dx:g} | {1e3 * peak:.2f} | {change} | {1e3 * sink:.2f} | "
                      f"{100 * compaction:.1f} |")
                previous = peak
            dx = np.array([r[1] for r in mine])
            pts = np.array([r[2][2:] for r in mine])
            row[1].plot(1e3 * dx, 1e3 * pts[:, 0], "o" + styles[label], color="k", label=f"peak, {label}")
            row[1].plot(1e3 * dx, 1e3 * pts[:, 1], "s" + styles[label], color="tab:red", label=f"sink, {label}")
        row[0].set(xlabel="time (ms)", ylabel="mid-span deflection, bottom face (mm)", title=f"{specimen}, 1.2 m")
        row[0].legend(fontsize=7, ncol=2)
        row[1].set(xlabel="particle spacing (mm)", ylabel="mm", title=f"{specimen}: peak deflection and the weight's sink")
        row[1].invert_xaxis()
        row[1].set_ylim(bottom=0)
        row[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(figure, dpi=130)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
