"""Parametric drop-weight studies: the run cases of a study, per-run measurements on a common
time grid, the aggregated study Dataset and the summary table against the experiment.

A study crosses specimens x drop heights x particle spacings (``config/config.yaml``,
described in ``workflow/schemas/config.schema.yaml``).
"""

import numpy as np
import xarray as xr

from .config import ConfigError, check_material, schema_default
from .run_output import HISTORIES, check_run_output


def label(value, unit):
    """A number as a file-name label: label(0.025, 'mm') -> '25mm', label(0.15, 'm') -> '0.15m'."""
    return f"{value * 1e3:g}mm" if unit == "mm" else f"{value:g}{unit}"


def run_case(study, specimen_file, drop_height, spacing, materials_file, name, particles=None, impact_speed=None):
    """The impact case (schemas/impact.schema.yaml) of one run of the study; ``impact_speed``
    (m/s) replaces sqrt(2 g H) (a measured speed)."""
    case = {
        "name": name,
        "specimen": str(specimen_file),
        "materials": str(materials_file),
        "drop_height": float(drop_height),
        "model": study["model"],
        "spacing": float(spacing),
        "snapshots": list(study["snapshots"]),
        "solver": dict(study["solver"]),
        "time": {"end": float(study["end_time"]), "output_interval": float(study["output_interval"])},
    }
    if particles is not None:
        case["particles"] = str(particles)
    if impact_speed is not None:
        case["impact_speed"] = float(impact_speed)
    return case


def estimate_cost(case, materials):
    """Particles and time steps of a run, estimated before it is built: the modelled box over
    dx^3, and end time over dt = CFL h / c_max (c_max the largest P-wave speed)."""
    from .impact import FACTOR
    from .specimen import load_specimen

    spec = load_specimen(case["specimen"])
    dx = case["spacing"]
    n = spec["length"] * spec["width"] * spec["depth"] / FACTOR[case["model"]] / dx ** 3
    c_max = 0.0
    for name, m in materials.items():
        m = check_material(dict(m), where=f"materials.{name}", spacing=dx)
        E, nu, rho = m["youngs_modulus"], m.get("poisson_ratio", 0.0), m["density"]
        c_max = max(c_max, np.sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / rho))
    solver = case.get("solver", {})
    dt = (solver.get("cfl", schema_default("case", "solver.cfl"))
          * solver.get("smoothing_length_ratio", schema_default("case", "solver.smoothing_length_ratio")) * dx / c_max)
    return int(n), int(np.ceil(case["time"]["end"] / dt))


# --- per-run post-processing ----------------------------------------------------------------
def time_grid(end, interval):
    """The study's common output times 0, interval, ..., end (s)."""
    return np.arange(int(round(end / interval)) + 1) * interval


MEASUREMENT = {"deflection": "bottom_face", "force": "contact", "frame_interval": 2.0e-4}


def measured_like(ds, measurement=None):
    """The run's deflection and force histories as the experiment measured them
    (``measurement``: study.measurement in the config schema):

    * deflection ``bottom_face``: the bottom face at mid-span; ``mid_height_relative_to_support``:
      the mid-height point at mid-span less the mid-height point above the support (DIC);
    * force ``contact``: the striker-beam contact force; ``weight_deceleration``: the weight's
      mass times its deceleration -m dv/dt, with v sampled every ``frame_interval`` (a camera)
      and differentiated by central differences, linear between frames.

    Returns (deflection, force) DataArrays on the run's time axis."""
    m = {**MEASUREMENT, **(measurement or {})}
    w = ds.midspan_displacement
    if m["deflection"] == "mid_height_relative_to_support":
        w = ds.midspan_deflection_mid_height
    f = ds.impact_force
    if m["force"] == "weight_deceleration":
        t = ds.time.values
        frames = np.arange(0.0, t[-1] + 1e-12, m["frame_interval"])
        v = np.interp(frames, t, ds.striker_velocity.values)
        force = -float(ds.attrs["striker_mass_kg"]) * np.gradient(v, frames)
        f = f.copy(data=np.interp(t, frames, force)).assign_attrs(
            units="N", long_name=f"weight's mass x deceleration, velocity sampled every {m['frame_interval']:g} s")
    return w, f


def _impulse(ds, f, measurement):
    """The contact impulse from the solver's accumulated striker impulse when the force is the
    contact force (exact: the sampled force chatters between samples), else the time integral
    of the sampled force."""
    if {**MEASUREMENT, **(measurement or {})}["force"] == "contact":
        return float(ds.striker_impulse[-1])
    return float(np.trapezoid(f.values, f.time.values))


def postprocess_run(ds, end, interval, residual_window, measurement=None):
    """One run's histories on the common time grid (NaN after an early stop, never
    extrapolated) and its measurements as scalar variables with units; the deflection and
    force are those of ``measured_like`` (the histories ``midspan_displacement`` and
    ``impact_force`` then hold them, the raw peak contact force is ``peak_contact_force``)."""
    check_run_output(ds, ds.attrs.get("title", "run"))
    t = time_grid(end, interval)
    t_run = ds.time.values
    w, f = measured_like(ds, measurement)
    out = {}
    for name in HISTORIES:
        source = {"midspan_displacement": w, "impact_force": f}.get(name, ds[name])
        values = np.interp(t, t_run, source.values, left=np.nan, right=np.nan)
        values[t > t_run[-1] * (1 + 1e-9)] = np.nan
        out[name] = ("time", values, dict(source.attrs))
    complete = str(ds.attrs.get("status", "complete")) == "complete"
    tail = w.where(ds.time >= t_run[-1] - residual_window, drop=True)
    peak = int(np.argmax(w.values))
    # a residual needs a record twice the window, and a window that starts after the peak
    long_enough = complete and t_run[-1] >= 2 * residual_window and t_run[-1] - residual_window > t_run[peak]
    reaction = ds.support_reaction

    def scalar(value, units, long_name):
        return ((), float(value), {"units": units, "long_name": long_name})

    out.update(
        peak_midspan_displacement=scalar(w.max(), "m", "largest mid-span deflection"),
        time_to_peak_displacement=scalar(t_run[peak], "s", "time of the largest mid-span deflection"),
        residual_midspan_displacement=scalar(tail.mean() if long_enough else np.nan, "m",
                                             f"mean mid-span deflection over the last {residual_window:g} s "
                                             "(NaN if the run stopped early, is shorter than twice that, or "
                                             "the window starts before the peak)"),
        residual_oscillation=scalar((tail.max() - tail.min()) / 2 if long_enough else np.nan, "m",
                                    "half the peak-to-peak mid-span deflection in the residual window"),
        peak_impact_force=scalar(f.max(), "N", f"largest impact force ({f.attrs.get('long_name', 'contact force')})"),
        peak_contact_force=scalar(ds.impact_force.max(), "N", "largest striker-beam contact force"),
        time_to_peak_force=scalar(t_run[int(np.argmax(f.values))], "s", "time of the largest contact force"),
        impact_impulse=scalar(_impulse(ds, f, measurement), "N s", "time integral of the impact force"),
        peak_support_reaction=scalar(reaction.max(), "N", "largest total support reaction (upwards)"),
        max_damage_end=scalar(ds.max_damage[-1], "1", "largest tensile damage at the end of the run"),
        open_crack_fraction_end=scalar(ds.open_crack_fraction[-1], "1",
                                       "volume share of the concrete with a stress-free crack at the end"),
        max_crack_opening_end=scalar(ds.max_crack_opening[-1], "m", "largest crack opening reached by the end"),
        drop_energy=scalar(ds.attrs["drop_energy_J"], "J", "kinetic energy of the striker at impact, m v^2 / 2"),
        max_energy_error=scalar(np.abs(ds.energy_error).max(), "J", "largest energy-balance error"),
        rigid_plastic_deflection=scalar(ds.attrs.get("rigid_plastic_deflection_m", np.nan), "m",
                                        "rigid-plastic estimate m g H / P_collapse of the peak deflection"),
        peak_midspan_moment=scalar(ds.midspan_moment.max(), "N m", "largest sagging moment at mid-span"),
        section_yield_moment=scalar(ds.attrs.get("section_yield_moment_Nm", np.nan), "N m",
                                    "yield moment M_y of the section analysis (first tension bar at f_y)"),
        section_plastic_moment=scalar(ds.attrs.get("section_plastic_moment_Nm", np.nan), "N m",
                                      "ultimate (plastic) moment M_u of the section analysis"),
        static_collapse_load=scalar(ds.attrs.get("static_collapse_load_N", np.nan), "N",
                                    "static collapse load 4 M_p / L from the section analysis"),
        impact_speed=scalar(ds.attrs["impact_speed_m_s"], "m s-1", "striker speed at impact sqrt(2 g H)"),
        particles=scalar(ds.attrs["particles"], "1", "particles in the modelled part"),
        steps=scalar(ds.attrs["steps"], "1", "time steps taken"),
        wall_time=scalar(ds.attrs["wall_time_s"], "s", "wall-clock time of the time loop"),
        complete=scalar(complete, "1", "1 if the run reached its end time, 0 if it stopped early"),
        peak_reached=scalar(peak < len(t_run) - 1, "1",
                            "1 if the deflection peaked before the last sample (0: still rising; the "
                            "peak is a lower bound)"),
    )
    coords = {"time": ("time", t, {"units": "s", "long_name": "simulated time", "standard_name": "time"})}
    keep = ("specimen", "model", "drop_height_m", "spacing_m", "status", "sphrc_version", "git_revision",
            "numba_threads")
    attrs = {k: ds.attrs[k] for k in keep if k in ds.attrs}
    attrs["measurement"] = str({**MEASUREMENT, **(measurement or {})})
    return xr.Dataset(out, coords=coords, attrs=attrs)


def aggregate(runs):
    """One Dataset over (specimen, drop_height, spacing, time) from postprocessed runs."""
    parts = []
    for ds in runs:
        coords = {"specimen": [str(ds.attrs["specimen"])], "drop_height": [float(ds.attrs["drop_height_m"])],
                  "spacing": [float(ds.attrs["spacing_m"])]}
        parts.append(ds.expand_dims(coords))
    out = xr.combine_by_coords(parts, combine_attrs="override", join="outer")  # variable attrs from the first run
    out = out.reindex(specimen=list(dict.fromkeys(str(ds.attrs["specimen"]) for ds in runs)))  # study order
    out.attrs = {}
    out.specimen.attrs.update(long_name="specimen (Fujikake et al. 2009)")
    out.drop_height.attrs.update(units="m", long_name="drop height of the striker")
    out.spacing.attrs.update(units="m", long_name="particle spacing")
    if out.sizes["specimen"] * out.sizes["drop_height"] * out.sizes["spacing"] != len(runs):
        raise ValueError(f"{len(runs)} runs do not fill the specimen x drop_height x spacing grid")
    return out


# --- measured values -------------------------------------------------------------------------
QUANTITIES = {  # quantity: {unit: factor to SI}
    "peak_midspan_displacement": {"mm": 1e-3, "m": 1.0},
    "residual_midspan_displacement": {"mm": 1e-3, "m": 1.0},
    "residual_record_mean_displacement": {"mm": 1e-3, "m": 1.0},
    "time_to_peak_displacement": {"ms": 1e-3, "s": 1.0},
    "peak_impact_force": {"kN": 1e3, "N": 1.0},
    "peak_support_reaction": {"kN": 1e3, "N": 1.0},
    "impact_impulse": {"N s": 1.0, "kN ms": 1.0},
    "impact_speed": {"m/s": 1.0, "m s-1": 1.0},
    "drop_mass": {"kg": 1.0},
}
MEASUREMENT_COLUMNS = ["specimen", "drop_height", "quantity", "value", "unit", "source"]
HISTORY_QUANTITIES = {"midspan_displacement": {"mm": 1e-3, "m": 1.0},
                      "impact_force": {"kN": 1e3, "N": 1.0},
                      "support_reaction": {"kN": 1e3, "N": 1.0}}
HISTORY_COLUMNS = ["specimen", "drop_height", "quantity", "time_ms", "value", "unit", "source"]


def _read_table(path, columns, quantities):
    import pandas as pd

    df = pd.read_csv(path, comment="#", skipinitialspace=True, dtype={"unit": str, "source": str})
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise ConfigError(f"{path}: missing columns {missing}; the columns are {columns}")
    for row, r in df.iterrows():
        where = f"{path} row {row + 2}"  # +1 for the header, +1 for 1-based lines (comments excluded)
        if r.quantity not in quantities:
            raise ConfigError(f"{where}: column 'quantity' = {r.quantity!r} is not allowed; allowed: "
                              f"{sorted(quantities)}")
        if pd.notna(r.value) and r.unit not in quantities[r.quantity]:
            raise ConfigError(f"{where}: column 'unit' = {r.unit!r} is not allowed for {r.quantity}; "
                              f"allowed: {sorted(quantities[r.quantity])}")
        if pd.notna(r.value) and (pd.isna(r.source) or not str(r.source).strip()):
            raise ConfigError(f"{where}: a value needs a 'source' (where it was read from)")
    df["si_value"] = [v * quantities[q].get(u, np.nan) if np.isfinite(v) else np.nan
                      for q, v, u in zip(df.quantity, df.value.astype(float), df.unit)]
    return df


def load_measurements(path):
    """The measured values (tidy CSV: specimen, drop_height, quantity, value, unit, source) with
    an added ``si_value`` column; an empty value means not known."""
    return _read_table(path, MEASUREMENT_COLUMNS, QUANTITIES)


def load_histories(path):
    """Digitised measured histories (tidy CSV: specimen, drop_height, quantity, time_ms, value,
    unit, source), ``si_value`` and ``time`` (s) added."""
    df = _read_table(path, HISTORY_COLUMNS, HISTORY_QUANTITIES)
    df["time"] = df.time_ms.astype(float) * 1e-3
    return df


def _rows(df, specimen, drop_height, quantity):
    return df[(df.specimen == specimen) & np.isclose(df.drop_height.astype(float), drop_height)
              & (df.quantity == quantity) & df.si_value.notna()]


def measured(df, specimen, drop_height, quantity):
    """The measured SI value and its source, or (NaN, None) when no value exists. With an
    optional ``sample`` column (one row per specimen tested), the row of sample ``mean``."""
    sel = _rows(df, specimen, drop_height, quantity)
    if "sample" in df.columns and (sel["sample"].astype(str) == "mean").any():
        sel = sel[sel["sample"].astype(str) == "mean"]
    if sel.empty:
        return np.nan, None
    return float(sel.si_value.iloc[0]), str(sel.source.iloc[0])


def measured_samples(df, specimen, drop_height, quantity):
    """SI values of the single specimens tested (rows whose ``sample`` is not ``mean``)."""
    if "sample" not in df.columns:
        return np.zeros(0)
    sel = _rows(df, specimen, drop_height, quantity)
    return sel.si_value[sel["sample"].astype(str) != "mean"].to_numpy(float)


# --- summary -----------------------------------------------------------------------------------
SUMMARY = [  # (variable, column, scale to the column's unit)
    ("impact_speed", "impact_speed_m_s", 1.0),
    ("peak_midspan_displacement", "peak_displacement_mm", 1e3),
    ("time_to_peak_displacement", "time_to_peak_ms", 1e3),
    ("residual_midspan_displacement", "residual_displacement_mm", 1e3),
    ("peak_impact_force", "peak_impact_force_kN", 1e-3),
    ("impact_impulse", "impact_impulse_Ns", 1.0),
    ("peak_support_reaction", "peak_support_reaction_kN", 1e-3),
    ("rigid_plastic_deflection", "rigid_plastic_estimate_mm", 1e3),
]
COMPARED = [("peak_midspan_displacement", "mm", 1e3), ("residual_midspan_displacement", "mm", 1e3),
            ("time_to_peak_displacement", "ms", 1e3), ("peak_impact_force", "kN", 1e-3),
            ("peak_support_reaction", "kN", 1e-3), ("impact_impulse", "N s", 1.0), ("impact_speed", "m/s", 1.0)]


def summary_table(study, measurements, reduced=None):
    """One row per run with its measurements (``SUMMARY`` columns), and one row per compared
    quantity and run: simulated, measured (NaN where the experiment has no value), relative
    difference and source; with ``reduced`` (reduced.aggregate) the 2DOF value of the same
    drop and its difference from the measured value beside them. Returns (runs, comparisons)
    DataFrames."""
    import pandas as pd

    rows, comparisons = [], []
    for sp in study.specimen.values:
        for h in study.drop_height.values:
            two = reduced.sel(specimen=sp, drop_height=h) if reduced is not None else None
            for dx in study.spacing.values:
                run = study.sel(specimen=sp, drop_height=h, spacing=dx)
                key = {"specimen": str(sp), "drop_height_m": float(h), "spacing_mm": float(dx) * 1e3}
                row = {**key, "complete": bool(run.complete), "peak_reached": bool(run.peak_reached)}
                for var, col, scale in SUMMARY:
                    row[col] = float(run[var]) * scale
                if two is not None:
                    row.update(peak_displacement_2dof_mm=float(two.peak_midspan_displacement) * 1e3,
                               residual_displacement_2dof_mm=float(two.residual_midspan_displacement) * 1e3,
                               peak_impact_force_2dof_kN=float(two.peak_impact_force) * 1e-3)
                row.update(particles=int(run.particles), steps=int(run.steps), wall_time_s=float(run.wall_time),
                           particle_steps_per_s=float(run.particles * run.steps / run.wall_time))
                missing = []
                for var, unit, scale in COMPARED:
                    value, source = measured(measurements, str(sp), float(h), var)
                    sim = float(run[var]) * scale
                    row_2dof = {}
                    if two is not None:
                        v2 = float(two[var]) * scale if var in two else np.nan
                        row_2dof = {"2dof": v2, "2dof_difference_percent": 100 * (v2 / (value * scale) - 1)}
                    comparisons.append({**key, "quantity": var, "unit": unit, "simulated": sim,
                                        "measured": value * scale, "difference_percent": 100 * (sim / (value * scale) - 1),
                                        **row_2dof, "source": source or ""})
                    if source is None:
                        missing.append(var)
                row["no_measured_value"] = ", ".join(missing)
                rows.append(row)
    return pd.DataFrame(rows), pd.DataFrame(comparisons)


def write_summary(runs, comparisons, csv_path, md_path, title):
    """The run table as CSV (with the comparisons' measured values and differences as extra
    columns) and both tables as Markdown, followed by the comparisons that had no value."""
    wide = comparisons.pivot_table(index=["specimen", "drop_height_m", "spacing_mm"], columns="quantity",
                                   values=["measured", "difference_percent"], dropna=False, sort=False)
    units = {q: u.replace(" ", "").replace("/", "_") for q, u, _ in COMPARED}
    wide.columns = [f"measured_{q}_{units[q]}" if stat == "measured" else f"difference_{q}_percent"
                    for stat, q in wide.columns]
    runs.merge(wide.reset_index(), on=["specimen", "drop_height_m", "spacing_mm"]).to_csv(
        csv_path, index=False, float_format="%.6g")
    have = comparisons[comparisons.measured.notna()]
    lacking = runs[runs.no_measured_value != ""]
    notes = "\n".join(f"- {r.specimen}, H = {r.drop_height_m:g} m, dx = {r.spacing_mm:g} mm: {r.no_measured_value}"
                       for r in lacking.itertuples())
    with open(md_path, "w") as fh:
        fh.write(f"# {title}\n\n## Runs\n\n{runs.drop(columns='no_measured_value').to_markdown(index=False, floatfmt='.4g')}\n\n"
                 "## Against the experiment\n\n"
                 + (have.to_markdown(index=False, floatfmt=".4g") if len(have) else "No run had a measured value to compare with.")
                 + "\n\n## Comparisons without a measured value\n\n"
                 + (notes or "none: every comparison had a measured value") + "\n")
