"""Figures of a drop-weight study (the aggregated Dataset of ``study.aggregate``), in the style
of ``plots.STYLE``: mid-span displacement, force, reaction and moment histories, peaks against
drop height, energy budget, damage side views and resolution convergence. Measured values and
digitised histories are drawn in black where they exist."""

import numpy as np
import pandas as pd
import xarray as xr

from .plots import STYLE, plt
from .study import measured

EXPERIMENT = {"color": "k", "ls": "none", "marker": "o", "ms": 3, "mfc": "none"}


def _save(fig, png, pdf):
    fig.savefig(png)
    fig.savefig(pdf)
    plt.close(fig)


def _panels(ds, rows=1, height=3.2):
    n = ds.sizes["specimen"]
    fig, ax = plt.subplots(rows, n, figsize=(4.6 * n, height * rows), squeeze=False, constrained_layout=True)
    return fig, ax


def _finest(ds):
    return ds.sel(spacing=ds.spacing.min())


def _colours(ds):
    return {float(h): f"C{k}" for k, h in enumerate(ds.drop_height.values)}


def _overlay(a, histories, specimen, height, quantity, scale, colour):
    if histories is None:
        return 0
    sel = histories[(histories.specimen == specimen) & np.isclose(histories.drop_height.astype(float), height)
                    & (histories.quantity == quantity) & histories.si_value.notna()]
    if len(sel):
        a.plot(sel.time * 1e3, sel.si_value * scale, **{**EXPERIMENT, "mec": colour},
               label=f"experiment H = {height:g} m")
    return len(sel)


def _no_data_note(a, found):
    if not found:
        a.text(0.98, 0.02, "no measured history available", transform=a.transAxes, ha="right",
               va="bottom", fontsize=7, color="0.4")


def plot_displacement_histories(ds, histories, png, pdf):
    """Mid-span deflection against time, one panel per specimen, one line per drop height
    (finest spacing), digitised measured histories overlaid."""
    fine, colours = _finest(ds), _colours(ds)
    with plt.rc_context(STYLE):
        fig, ax = _panels(ds)
        for a, sp in zip(ax[0], ds.specimen.values):
            found = 0
            for h in ds.drop_height.values:
                run = fine.sel(specimen=sp, drop_height=h)
                a.plot(run.time * 1e3, run.midspan_displacement * 1e3, color=colours[float(h)], label=f"H = {h:g} m")
                found += _overlay(a, histories, sp, float(h), "midspan_displacement", 1e3, colours[float(h)])
            _no_data_note(a, found)
            a.set(xlabel="time (ms)", ylabel="mid-span displacement (mm)",
                  title=f"{sp}: mid-span displacement (dx = {float(fine.spacing) * 1e3:g} mm)")
            a.legend(fontsize=7)
        _save(fig, png, pdf)


def plot_force_histories(ds, histories, png, pdf):
    """Impact force (striker on beam) and total support reaction against time."""
    fine, colours = _finest(ds), _colours(ds)
    with plt.rc_context(STYLE):
        fig, ax = _panels(ds, rows=2)
        for col, sp in enumerate(ds.specimen.values):
            for row, (var, title) in enumerate([("impact_force", "impact force"),
                                                ("support_reaction", "support reaction (both supports)")]):
                a, found = ax[row, col], 0
                for h in ds.drop_height.values:
                    run = fine.sel(specimen=sp, drop_height=h)
                    a.plot(run.time * 1e3, run[var] / 1e3, color=colours[float(h)], lw=0.9, label=f"H = {h:g} m")
                    found += _overlay(a, histories, sp, float(h), var, 1e-3, colours[float(h)])
                _no_data_note(a, found)
                a.set(xlabel="time (ms)", ylabel=f"{title} (kN)", title=f"{sp}: {title}")
                a.legend(fontsize=7)
        _save(fig, png, pdf)


def plot_moment_histories(ds, png, pdf):
    """Bending moment at mid-span against time (finest spacing, one line per drop height),
    with the section analysis' yield and ultimate moments M_y and M_u (static, no rate
    effects) as horizontal lines."""
    if "midspan_moment" not in ds:
        raise ValueError("the study's histories have no 'midspan_moment': they were aggregated from runs of a "
                         "version before the section cuts; re-run the study's runs (snakemake --forcerun "
                         "simulate_impact)")
    fine, colours = _finest(ds), _colours(ds)
    with plt.rc_context(STYLE):
        fig, ax = _panels(ds)
        for a, sp in zip(ax[0], ds.specimen.values):
            run0 = fine.sel(specimen=sp).isel(drop_height=0)
            for h in ds.drop_height.values:
                run = fine.sel(specimen=sp, drop_height=h)
                a.plot(run.time * 1e3, run.midspan_moment / 1e3, color=colours[float(h)], lw=0.9, label=f"H = {h:g} m")
            for var, ls, name in (("section_yield_moment", ":", "M_y"), ("section_plastic_moment", "--", "M_u")):
                if np.isfinite(run0[var]):
                    a.axhline(float(run0[var]) / 1e3, color="0.3", ls=ls, lw=0.8, label=f"{name} (section analysis, static)")
            a.axhline(0.0, color="0.6", lw=0.5)
            a.set(xlabel="time (ms)", ylabel="mid-span moment (kN m)",
                  title=f"{sp}: mid-span moment (dx = {float(fine.spacing) * 1e3:g} mm)")
            a.legend(fontsize=7)
        _save(fig, png, pdf)


def plot_peaks(ds, measurements, png, pdf, reduced=None):
    """Peak and residual mid-span deflection against drop height: simulation at every spacing,
    the rigid-plastic estimate m g H / P_collapse, the 2DOF model (``reduced``) and measured
    values where they exist."""
    with plt.rc_context(STYLE):
        fig, ax = _panels(ds, height=3.6)
        spacings = sorted(ds.spacing.values, reverse=True)
        for a, sp in zip(ax[0], ds.specimen.values):
            H = ds.drop_height.values
            for k, dx in enumerate(spacings):
                run = ds.sel(specimen=sp, spacing=dx)
                alpha = 0.4 + 0.6 * (k + 1) / len(spacings)
                a.plot(H, run.peak_midspan_displacement * 1e3, "o-", color="C0", alpha=alpha,
                       label=f"peak, SPH dx = {dx * 1e3:g} mm")
                a.plot(H, run.residual_midspan_displacement * 1e3, "s--", color="C1", alpha=alpha,
                       label=f"residual, SPH dx = {dx * 1e3:g} mm")
                rising = run.peak_reached.values == 0
                if rising.any():
                    a.plot(H[rising], run.peak_midspan_displacement.values[rising] * 1e3, "o", color="w",
                           mec="C0", ms=4, label="still rising at the end (lower bound)" if k == 0 else None)
            rp = ds.rigid_plastic_deflection.sel(specimen=sp).isel(spacing=0)
            a.plot(H, rp * 1e3, ":", color="k", label="rigid-plastic estimate m g H / P")
            if reduced is not None:
                two = reduced.sel(specimen=sp, drop_height=H)
                a.plot(H, two.peak_midspan_displacement * 1e3, "^-.", color="C2", label="peak, 2DOF")
                a.plot(H, two.residual_midspan_displacement * 1e3, "v-.", color="C2", mfc="none",
                       label="residual, 2DOF")
            missing = []
            for var, marker, name in [("peak_midspan_displacement", "o", "peak"),
                                      ("residual_midspan_displacement", "s", "residual")]:
                vals = np.array([measured(measurements, str(sp), float(h), var)[0] for h in H])
                if np.isfinite(vals).any():
                    a.plot(H, vals * 1e3, marker, color="k", ls="none", label=f"{name}, experiment")
                else:
                    missing.append(name)
            if missing:
                a.text(0.02, 0.98, "no measured " + " or ".join(missing) + " value", transform=a.transAxes,
                       va="top", fontsize=7, color="0.4")
            a.set(xlabel="drop height H (m)", ylabel="mid-span displacement (mm)", title=f"{sp}: peak and residual")
            a.set_xlim(0, H.max() * 1.08)
            a.set_ylim(bottom=0)
            a.legend(fontsize=6, loc="lower right")
        _save(fig, png, pdf)


ENERGY_PARTS = [  # label, expression on a run, colour
    ("kinetic", lambda r: r.kinetic_energy, "C0"),
    ("elastic (recoverable)", lambda r: r.elastic_energy, "C2"),
    ("plastic work", lambda r: r.plastic_work, "C3"),
    ("tensile damage", lambda r: r.damage_dissipation, "C1"),
    ("artificial viscosity", lambda r: -r.viscous_work, "C7"),
    ("contact", lambda r: -r.contact_work, "C4"),
    ("hourglass control", lambda r: -r.hourglass_work, "C8"),
    ("bond slip", lambda r: -r.bond_work, "C5"),
]


def _energy_input(r):
    """Drop energy plus the work of gravity: what the parts must add up to."""
    return r.drop_energy + r.gravity_work


def plot_energy_budget(ds, png, pdf):
    """Where the drop energy goes: the parts against time at the largest drop height (stacked,
    with the input as a line), and their shares at the end of each run."""
    fine = _finest(ds)
    with plt.rc_context(STYLE):
        fig, ax = _panels(ds, rows=2, height=3.3)
        for col, sp in enumerate(ds.specimen.values):
            run = fine.sel(specimen=sp, drop_height=ds.drop_height.max())
            t = run.time.values * 1e3
            parts = [np.nan_to_num(f(run).values, nan=0.0) for _, f, _ in ENERGY_PARTS]
            valid = np.isfinite(run.kinetic_energy.values)
            ax[0, col].stackplot(t[valid], *[p[valid] for p in parts], labels=[n for n, _, _ in ENERGY_PARTS],
                                 colors=[c for _, _, c in ENERGY_PARTS], alpha=0.8)
            ax[0, col].plot(t, _energy_input(run), "k--", lw=1, label="drop energy + gravity work")
            ax[0, col].set(xlabel="time (ms)", ylabel="energy (J, whole beam)",
                           title=f"{sp}, H = {float(run.drop_height):g} m: energy budget")
            ax[0, col].legend(fontsize=6, loc="lower right")
            H = ds.drop_height.values
            bottom = np.zeros(len(H))
            for name, f, c in ENERGY_PARTS:
                share = np.array([_share(fine.sel(specimen=sp, drop_height=h), f) for h in H])
                ax[1, col].bar(np.arange(len(H)), share, bottom=bottom, color=c, label=name)
                bottom += share
            ax[1, col].set_xticks(np.arange(len(H)), [f"{h:g}" for h in H])
            ax[1, col].set(xlabel="drop height H (m)", ylabel="share of the input at the end (%)",
                           title=f"{sp}: energy at the end of the run")
        _save(fig, png, pdf)


def _share(run, f):
    last = int(np.flatnonzero(np.isfinite(run.kinetic_energy.values))[-1])
    return 100 * float(f(run).isel(time=last) / _energy_input(run).isel(time=last))


def face_view(run):
    """The final state of the concrete as (x, z) grids on the lattice columns: deformed
    coordinates, crack damage and the largest crack opening reached (largest over the three
    crack normals) of the side face y = max, the face a photograph of the test shows, and the largest compaction -eps_v^p through the width
    (crushing under the striker starts at the mid-plane). Mirrored about mid-span (x = 0)
    unless the run modelled the whole beam. ``run`` is one run's output."""
    concrete = run.material_index.values == 0
    X = run.reference_position.values[concrete]
    x = X + run.displacement.values[concrete]
    df = pd.DataFrame({"X": np.round(X[:, 0], 9), "Z": np.round(X[:, 2], 9), "x": x[:, 0], "z": x[:, 2],
                       "damage": run.damage.values[concrete].max(axis=1),
                       "crack_opening": run.crack_opening.values[concrete].max(axis=1),
                       "compaction": -run.volumetric_plastic_strain.values[concrete]})
    face = df[np.isclose(X[:, 1], X[:, 1].max())]
    grids = {k: face.pivot(index="Z", columns="X", values=k).values for k in ("x", "z", "damage", "crack_opening")}
    grids["compaction"] = df.pivot_table(index="Z", columns="X", values="compaction", aggfunc="max").values
    if run.attrs.get("model", "quarter") != "full":
        grids = {k: np.concatenate([(-g if k == "x" else g)[:, ::-1], g], axis=1) for k, g in grids.items()}
    return grids


# crack-width classes of the side views, mm: below the first no crack is drawn
CRACK_WIDTHS_MM = (0.01, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0)


def plot_damage(run_files, png, pdf):
    """Side views of the final state, one row per run (whole span, deformation at true
    scale): the largest crack opening reached, h d kappa (paper Fig. 3 shows the cracks), in
    width classes as a crack map would give them, and compaction, the crushing under the
    striker (paper Fig. 5)."""
    from matplotlib.colors import BoundaryNorm

    runs = [xr.open_dataset(f) for f in run_files]
    widths = BoundaryNorm(CRACK_WIDTHS_MM, 256)
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(len(runs), 2, figsize=(13, 1.7 * len(runs) + 0.9), squeeze=False,
                               constrained_layout=True)
        for row, run in enumerate(runs):
            g = face_view(run)
            w = g["crack_opening"] * 1e3  # mm; below the first class no crack is drawn
            g["crack_opening"] = np.where(w >= CRACK_WIDTHS_MM[0], w, np.nan)
            what = (f"{run.attrs['specimen']}, H = {float(run.attrs['drop_height_m']):g} m, "
                    f"t = {float(run.time[-1]) * 1e3:.0f} ms")
            for col, (var, cmap, norm, title) in enumerate([
                    ("crack_opening", "inferno_r", widths, "crack opening reached, side face (mm)"),
                    ("compaction", "viridis_r", plt.Normalize(0, max(float(np.nanmax(g["compaction"])), 1e-6)),
                     "compaction -eps_v^p through width")]):
                a = ax[row, col]
                a.pcolormesh(g["x"] * 1e3, g["z"] * 1e3, np.ones_like(g["x"]), cmap="Greys", vmin=0, vmax=8,
                             shading="nearest")  # the uncracked concrete, light grey
                mesh = a.pcolormesh(g["x"] * 1e3, g["z"] * 1e3, g[var], cmap=cmap, norm=norm, shading="nearest")
                fig.colorbar(mesh, ax=a, shrink=0.9, pad=0.01)
                a.set(aspect="equal", ylabel="z (mm)", title=f"{what}: {title}")
                a.title.set_fontsize(8)
                a.grid(False)
                if row == len(runs) - 1:
                    a.set_xlabel("x from mid-span (mm)")
        fig.suptitle("Side views at the end of the run (deformation at true scale)")
        _save(fig, png, pdf)
    for run in runs:
        run.close()


def plot_convergence(ds, png, pdf):
    """Resolution convergence: peak mid-span deflection against spacing for every drop
    height, and the deflection history at the largest drop height at every spacing."""
    with plt.rc_context(STYLE):
        fig, ax = _panels(ds, rows=2)
        colours = _colours(ds)
        dx = ds.spacing.values * 1e3
        for col, sp in enumerate(ds.specimen.values):
            for h in ds.drop_height.values:
                peaks = ds.peak_midspan_displacement.sel(specimen=sp, drop_height=h) * 1e3
                ax[0, col].plot(dx, peaks, "o-", color=colours[float(h)], label=f"H = {h:g} m")
            ax[0, col].set(xlabel="particle spacing dx (mm)", ylabel="peak mid-span displacement (mm)",
                           title=f"{sp}: peak against resolution")
            ax[0, col].set_xlim(0, dx.max() * 1.1)
            ax[0, col].legend(fontsize=7)
            top = ds.sel(specimen=sp, drop_height=ds.drop_height.max())
            for k, s in enumerate(ds.spacing.values):
                run = top.sel(spacing=s)
                ax[1, col].plot(run.time * 1e3, run.midspan_displacement * 1e3, color=f"C{k}",
                                label=f"dx = {s * 1e3:g} mm")
            ax[1, col].set(xlabel="time (ms)", ylabel="mid-span displacement (mm)",
                           title=f"{sp}, H = {float(top.drop_height):g} m: history at each spacing")
            ax[1, col].legend(fontsize=7)
        _save(fig, png, pdf)


def plot_design_chart(sweep, study, measurements, png, pdf):
    """2DOF contours of peak mid-span deflection and support rotation over drop mass x impact
    speed (``reduced.design_sweep``), with the study's SPH runs (finest spacing, their peak in
    mm) and the measured tests of the specimen marked; without a study (None) the contours only."""
    sp = str(sweep.attrs["specimen"])
    fine = _finest(study) if study is not None else None
    tests = measurements[(measurements.specimen == sp) & measurements.si_value.notna()] if measurements is not None \
        else pd.DataFrame(columns=["drop_height"])
    marks = []
    for h in sorted(set(tests.drop_height.astype(float))):
        m, v = measured(tests, sp, h, "drop_mass")[0], measured(tests, sp, h, "impact_speed")[0]
        if np.isfinite(m) and np.isfinite(v):
            marks.append((m, v, measured(tests, sp, h, "peak_midspan_displacement")[0]))
    M, V = sweep.drop_mass.values, sweep.impact_speed.values
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(1, 2, figsize=(9.2, 3.8), constrained_layout=True)
        for a, (var, scale, unit) in zip(ax, [("peak_midspan_displacement", 1e3, "mm"),
                                              ("support_rotation", 1.0, "degree")]):
            cs = a.contour(M, V, sweep[var].values.T * scale, levels=10, colors="C0", linewidths=0.8)
            a.clabel(cs, fontsize=6, fmt="%g")
            mass = float(sweep.attrs["striker_mass_kg"])
            for h in fine.drop_height.values if fine is not None else []:
                run = fine.sel(drop_height=h)
                a.plot(mass, float(run.impact_speed), "s", color="C3", ms=4)
                a.annotate(f"SPH {float(run.peak_midspan_displacement) * 1e3:.1f} mm", (mass, float(run.impact_speed)),
                           fontsize=6, color="C3", xytext=(4, 2), textcoords="offset points")
            for m, v, peak in marks:
                a.plot(m, v, **EXPERIMENT)
                a.annotate(f"test {peak * 1e3:.1f} mm" if np.isfinite(peak) else "test (no measured peak)", (m, v),
                           fontsize=6, xytext=(4, -8), textcoords="offset points")
            a.set(xlabel="drop mass (kg)", ylabel="impact speed (m/s)",
                  title=f"{sp}: 2DOF {'peak deflection' if unit == 'mm' else 'support rotation'} ({unit})")
        if fine is not None and fine.sizes["drop_height"]:
            ax[0].plot([], [], "s", color="C3", ms=4, label=f"SPH runs (dx = {float(fine.spacing) * 1e3:g} mm)")
        if marks:
            ax[0].plot([], [], **EXPERIMENT, label="tests")
        if ax[0].get_legend_handles_labels()[0]:
            ax[0].legend(fontsize=7, loc="upper right")
        _save(fig, png, pdf)


def plot_comparison(table, png, pdf):
    """Per drop, each quantity of ``validation.comparison_table``: the measured mean with the
    range of the single tests, SPH at every spacing (finest darkest), the 2DOF model and the
    published models; beside the residual, the tests' record mean (method 1) where given."""
    quantities = [("peak_midspan_displacement", "peak deflection (mm)"),
                  ("residual_midspan_displacement", "residual deflection (mm)"),
                  ("time_to_peak_displacement", "time to peak (ms)"), ("peak_impact_force", "peak force (kN)")]
    drops = table[["specimen", "drop_height_m"]].drop_duplicates().to_numpy()
    x = np.arange(len(drops))
    sph = sorted([c for c in table.columns if c.startswith("sph_dx")], key=lambda c: -float(c[6:-2]))
    fixed = {"specimen", "drop_height_m", "quantity", "unit", "measured_mean", "measured_min", "measured_max",
             "tests", "sph_error_percent", "converged", "source", "2dof", "viscosity_share_percent",
             "hourglass_share_percent"}
    others = [c for c in table.columns if c not in fixed and not c.startswith("sph_dx") and not c.endswith("error_percent")]
    record = table[table.quantity == "residual_record_mean_displacement"]  # only rows with a measured value
    record = record.set_index(["specimen", "drop_height_m"]).reindex([tuple(d) for d in drops]) if len(record) else record
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(1, 4, figsize=(15, 3.6), constrained_layout=True)
        for a, (var, ylabel) in zip(axes, quantities):
            sub = table[table.quantity == var].set_index(["specimen", "drop_height_m"]).loc[[tuple(d) for d in drops]]
            lo, hi = sub.measured_min.to_numpy(float), sub.measured_max.to_numpy(float)
            a.errorbar(x, sub.measured_mean, yerr=[sub.measured_mean - lo, hi - sub.measured_mean], fmt="o",
                       color="k", capsize=3, label="measured mean, range of the tests")
            for k, col in enumerate(sph):
                a.plot(x + 0.12, sub[col], "s", color="C0", alpha=0.35 + 0.65 * (k + 1) / len(sph),
                       label=f"SPH dx = {col[6:]}")
            if "2dof" in sub:
                a.plot(x - 0.12, sub["2dof"], "^", color="C2", label="2DOF (sphrc)")
            for k, col in enumerate(others):
                if sub[col].notna().any():
                    a.plot(x - 0.24, sub[col], "dvx+"[k % 4], color=f"C{3 + k}", label=col)
            if var == "residual_midspan_displacement" and len(record):
                a.plot(x, record.measured_mean, "o", mfc="none", color="k", label="measured record mean (method 1)")
                a.legend(fontsize=6)
            if not np.isfinite(sub.measured_mean.to_numpy(float)).any():
                a.text(0.02, 0.98, "no measured value", transform=a.transAxes, va="top", fontsize=7, color="0.4")
            a.set_xticks(x, [f"{sp}\nH = {h:g} m" for sp, h in drops], fontsize=6)
            a.set(ylabel=ylabel, title=ylabel.split(" (")[0])
            a.set_ylim(bottom=0)
        axes[0].legend(fontsize=6)
        _save(fig, png, pdf)


def plot_sensitivity(ds, base, png, pdf):
    """Change of the peak and residual mid-span deflection (per cent of the ``base`` specimen's,
    finest spacing, first drop height) for every other specimen of a sensitivity study."""
    fine = _finest(ds).isel(drop_height=0)
    ref = fine.sel(specimen=base)
    names = [str(s) for s in fine.specimen.values if str(s) != base]
    y = np.arange(len(names))
    with plt.rc_context(STYLE):
        fig, a = plt.subplots(figsize=(6.4, 0.45 * len(names) + 1.4), constrained_layout=True)
        for k, (var, label) in enumerate([("peak_midspan_displacement", "peak"),
                                          ("residual_midspan_displacement", "residual")]):
            change = [100 * (float(fine[var].sel(specimen=n)) / float(ref[var]) - 1) for n in names]
            a.barh(y + (k - 0.5) * 0.38, change, height=0.36, color=f"C{k}",
                   label=f"{label} ({float(ref[var]) * 1e3:.1f} mm for {base})")
        a.axvline(0, color="k", lw=0.8)
        a.set_yticks(y, names)
        a.set(xlabel="change against the base case (%)",
              title=f"Sensitivity, H = {float(fine.drop_height):g} m, dx = {float(fine.spacing) * 1e3:g} mm")
        a.legend(fontsize=7)
        _save(fig, png, pdf)
