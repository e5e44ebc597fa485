"""Where the artificial viscosity works: the per-particle viscous work of drop-weight runs
(output field particle_viscous_work) by region and by crack state, and a side view of it.
Run from the repository root on run files of any study:
`python docs/scripts/viscous_work_map.py FIGURE.png RUN.nc [RUN.nc ...]`."""

import sys

import matplotlib
import numpy as np
import xarray as xr
import yaml

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def shares(ds):
    """Per cent of the run's viscous work (the modelled part's) by region and crack state."""
    X = ds.reference_position.values
    w = -ds.particle_viscous_work.values  # dissipated: positive
    total = w.sum()
    depth = X[:, 2].max() - X[:, 2].min() + float(ds.spacing_m)
    top = X[:, 2].max()
    d = ds.damage.values.max(axis=1)
    support = 0.5 * yaml.safe_load(ds.attrs["specimen_config"])["span"]
    regions = {
        "under the striker (|x| < depth / 2, top half)": (np.abs(X[:, 0]) < depth / 2) & (X[:, 2] > top - depth / 2),
        "mid-span block (|x| < 2 depth)": np.abs(X[:, 0]) < 2 * depth,
        "over the support (|x - L / 2| < depth / 2, bottom half)":
            (np.abs(np.abs(X[:, 0]) - support) < depth / 2) & (X[:, 2] < top - depth / 2),
        "stress-free crack (d = 1)": d >= 1.0,
        "cracked, d < 1": (d > 0) & (d < 1.0),
        "uncracked": d == 0,
    }
    return {name: 100 * w[mask].sum() / total for name, mask in regions.items()}, total


def side_view(ax, ds):
    """Viscous work per unit side area (summed over the width) on the x-z lattice, J/m^2."""
    X, dx = ds.reference_position.values, float(ds.spacing_m)
    w = -ds.particle_viscous_work.values
    ix = np.rint((X[:, 0] - X[:, 0].min()) / dx).astype(int)
    iz = np.rint((X[:, 2] - X[:, 2].min()) / dx).astype(int)
    grid = np.zeros((iz.max() + 1, ix.max() + 1))
    np.add.at(grid, (iz, ix), w / dx ** 2)
    extent = np.array([X[:, 0].min(), X[:, 0].max(), X[:, 2].min(), X[:, 2].max()]) * 1e3
    im = ax.imshow(grid, origin="lower", extent=extent + np.array([-1, 1, -1, 1]) * dx * 500,
                   aspect="equal", cmap="magma_r", norm=matplotlib.colors.PowerNorm(0.5, vmin=0))
    plt.colorbar(im, ax=ax, label="viscous work (J/m$^2$ of side face)", shrink=0.8)
    ax.set(xlabel="x from mid-span (mm)", ylabel="z (mm)")


def main(figure, paths):
    fig, axes = plt.subplots(len(paths), 1, figsize=(9, 2.6 * len(paths)), squeeze=False)
    for ax, path in zip(axes[:, 0], paths):
        ds = xr.open_dataset(path)
        parts, total = shares(ds)
        frame = yaml.safe_load(ds.attrs["materials_config"])["materials"]["concrete"].get("crack_frame", "fixed")
        title = (f"{ds.attrs['specimen']}, H = {ds.attrs['drop_height_m']:g} m, dx = {1e3 * ds.attrs['spacing_m']:g} mm,"
                 f" {frame} crack frame")
        print(f"{title}: viscous work {total:.1f} J of the modelled part")
        for name, value in parts.items():
            print(f"  {name}: {value:.0f} %")
        t, av = ds.time.values, -ds.viscous_work.values
        print("  done by " + ", ".join(f"{1e3 * tt:g} ms: {100 * np.interp(tt, t, av) / av[-1]:.0f} %"
                                       for tt in (1e-3, 2e-3, 5e-3)))
        side_view(ax, ds)
        ax.set_title(title + ": where the artificial viscosity worked", fontsize=9)
    fig.tight_layout()
    fig.savefig(figure, dpi=130)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
