"""Figures of runs, in one style: labelled axes with units, references dashed."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402
import yaml  # noqa: E402

from .config import load_case  # noqa: E402

STYLE = {"figure.dpi": 120, "axes.grid": True, "grid.alpha": 0.3, "font.size": 9,
         "axes.spines.top": False, "axes.spines.right": False}


def bar_impact_reference(case):
    """1-D wave theory for a bar of length L (along the wall normal) hitting a rigid wall:
    contact force rho c0 A v0 (N) and contact time 2 L / c0 (s)."""
    lo, hi = np.array(case["geometry"]["lower"]), np.array(case["geometry"]["upper"])
    normal = np.abs(np.array(case["walls"][0]["normal"], float))
    axis = int(np.argmax(normal))
    size = hi - lo
    area = np.prod(np.delete(size, axis))
    m = case["material"]
    c0 = np.sqrt(m["youngs_modulus"] / m["density"])
    v0 = abs(case["initial_velocity"][axis])
    return m["density"] * c0 * area * v0, 2 * size[axis] / c0, axis


def plot_impact_case(run_files, case_file, png, pdf):
    """Wall force, probe velocity and energy budget of a bar-on-wall case at every spacing."""
    case = load_case(case_file)
    force_ref, t_ref, axis = bar_impact_reference(case)
    comp = "xyz"[axis]
    runs = [xr.open_dataset(f) for f in run_files]
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(1, 3, figsize=(11, 3.4), constrained_layout=True)
        for ds in runs:
            dx = load_case_attrs(ds)["geometry"]["spacing"]
            t = ds.time * 1e6
            label = f"dx = {dx * 1e3:g} mm"
            ax[0].plot(t, ds.wall_force.isel(wall=0).sel(component=comp) / 1e3, label=label)
            if ds.sizes["probe"]:
                ax[1].plot(t, ds.probe_velocity.isel(probe=0).sel(component=comp), label=label)
        ax[0].axhline(force_ref / 1e3, ls="--", c="k", lw=0.8, label="1-D theory")
        ax[0].axvline(t_ref * 1e6, ls=":", c="k", lw=0.8, label="2L/c0")
        ax[0].set(xlabel="time (µs)", ylabel="wall force (kN)", title="Contact force")
        v0 = case["initial_velocity"][axis]
        ax[1].axhline(-v0, ls="--", c="k", lw=0.8, label="rebound = impact speed")
        ax[1].set(xlabel="time (µs)", ylabel=f"velocity v{comp} (m/s)", title="Velocity of the free end")
        fine = runs[-1]
        t = fine.time * 1e6
        for name, label in [("kinetic_energy", "kinetic"), ("internal_energy", "strain"),
                            ("contact_work", "contact work"), ("energy_error", "balance error")]:
            ax[2].plot(t, fine[name], label=label)
        ax[2].set(xlabel="time (µs)", ylabel="energy (J)", title="Energy budget (finest run)")
        for a in ax:
            a.legend(fontsize=7)
        fig.suptitle(case["description"] or case["name"])
        fig.savefig(png)
        fig.savefig(pdf)
        plt.close(fig)


def load_case_attrs(ds):
    """The validated case a run was made from, read back from its global attributes."""
    return yaml.safe_load(ds.attrs["config"])


def plot_material_responses(materials_file, png, pdf, spacing=0.01, fast_rate=10.0):
    """Uniaxial compression, uniaxial tension and hydrostatic compression of each concrete, and
    uniaxial tension of each steel, quasi-static and at ``fast_rate`` (1/s) with rate effects."""
    from .config import load_yaml
    from .material_point import drive, hydrostatic, uniaxial

    mats = load_yaml(materials_file)["materials"]
    concretes = {k: m for k, m in mats.items() if m.get("model") == "concrete"}
    steels = {k: m for k, m in mats.items() if m.get("model") == "steel"}
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(1, 4, figsize=(14, 3.4), constrained_layout=True)
        for n, (name, mat) in enumerate(concretes.items()):
            for rate, ls in ((1e-5, "-"), (fast_rate, "--")):
                kw = {"ls": ls, "color": f"C{n}", "label": f"{name}, {rate:g}/s"}
                c = drive(mat, [uniaxial(rate, -0.004, 400)], spacing)
                ax[0].plot(-c.strain[:, 0, 0] * 1e3, -c.stress[:, 0, 0] / 1e6, **kw)
                t = drive(mat, [uniaxial(rate, 0.014, 3000)], spacing)
                ax[1].plot(t.strain[:, 0, 0] * 1e3, t.stress[:, 0, 0] / 1e6, **kw)
                h = drive(mat, [hydrostatic(rate, -0.02, 400)], spacing)
                ev = -np.trace(h.strain.values, axis1=1, axis2=2)
                ax[2].plot(ev * 1e3, -np.trace(h.stress.values, axis1=1, axis2=2) / 1e6, **kw)
        for n, (name, mat) in enumerate(steels.items()):
            for rate, ls in ((1e-5, "-"), (fast_rate, "--")):
                s = drive(mat, [uniaxial(rate, 0.05, 500)], spacing)
                ax[3].plot(s.strain[:, 0, 0] * 1e2, s.stress[:, 0, 0] / 1e6, ls=ls, color=f"C{n}",
                           label=f"{name}, {rate:g}/s")
        ax[0].set(xlabel="axial strain (‰, compression)", ylabel="axial stress (MPa, compression)",
                  title="Concrete: uniaxial compression")
        ax[1].set(xlabel="axial strain (‰)", ylabel="axial stress (MPa)",
                  title=f"Concrete: uniaxial tension (crack band {spacing * 1e3:g} mm)")
        ax[2].set(xlabel="volumetric strain (‰, compaction)", ylabel="-I1 (MPa)",
                  title="Concrete: hydrostatic compression (cap)")
        ax[3].set(xlabel="axial strain (%)", ylabel="axial stress (MPa)", title="Steel: uniaxial tension")
        for a in ax:
            a.legend(fontsize=6)
        fig.suptitle("Material-point responses: quasi-static (solid) and with strain-rate effects (dashed)")
        fig.savefig(png)
        fig.savefig(pdf)
        plt.close(fig)


def plot_specimen_layout(model, path):
    """Elevation (x-z) and cross-section (y-z) of a specimen model, materials coloured."""
    spec = model.spec
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(1, 2, figsize=(12, 3.2), gridspec_kw={"width_ratios": [4, 1]},
                               constrained_layout=True)
        for k, name in enumerate(model.material_names):
            sel = model.material == k
            size = 2 if k == 0 else 6
            ax[0].scatter(model.X[sel, 0] * 1e3, model.X[sel, 2] * 1e3, s=size, label=name,
                          alpha=0.25 if k == 0 else 1.0)
            near = sel & (np.abs(model.X[:, 0] - model.X[model.kind == 2, 0].min()) < model.spacing / 2) \
                if (model.kind == 2).any() else sel
            ax[1].scatter(model.X[near, 1] * 1e3, model.X[near, 2] * 1e3, s=size * 3, label=name)
        for x in (-spec["span"] / 2, spec["span"] / 2):
            if model.X[:, 0].min() <= x <= model.X[:, 0].max():
                ax[0].axvline(x * 1e3, ls=":", c="k", lw=0.8, label="support axis" if x > 0 else None)
        ax[0].set(xlabel="x from mid-span (mm)", ylabel="z (mm)", aspect="equal",
                  title=f"{spec['name']} {model.model} model, dx = {model.spacing * 1e3:g} mm: elevation")
        ax[1].set(xlabel="y (mm)", ylabel="z (mm)", aspect="equal", title="cross-section at the first stirrup")
        ax[0].legend(fontsize=7, markerscale=3, loc="upper right")
        fig.savefig(path)
        plt.close(fig)
