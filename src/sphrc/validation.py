"""Validation against measured tests: per drop (specimen, drop height) and quantity, the
measured mean and the spread of the single tests beside the SPH result at every spacing, the
2DOF model and published model predictions, with the error of each in per cent and whether
the SPH result converged (peak deflection within ``CONVERGED`` between the two finest
spacings)."""

import numpy as np
import pandas as pd

from .study import QUANTITIES, _read_table, measured, measured_samples

CONVERGED = 0.05
COMPARED = [("peak_midspan_displacement", "mm", 1e3), ("residual_midspan_displacement", "mm", 1e3),
            ("time_to_peak_displacement", "ms", 1e3), ("peak_impact_force", "kN", 1e-3),
            ("impact_impulse", "N s", 1.0), ("residual_record_mean_displacement", "mm", 1e3)]
# measured quantities that the simulation gives under another name: the thesis' method-1 residual
# (the mean over the last 5 ms of the DIC record) beside the study's residual, the mean over its
# last residual_window of the run, which is also a record mean (method 2, at rest, is the target)
SIMULATED_AS = {"residual_record_mean_displacement": "residual_midspan_displacement"}
PUBLISHED_COLUMNS = ["specimen", "drop_height", "model", "quantity", "value", "unit", "source"]


def load_published(path):
    """Published model predictions (tidy CSV: specimen, drop_height, model, quantity, value,
    unit, source), ``si_value`` added; these are not measurements."""
    return _read_table(path, PUBLISHED_COLUMNS, QUANTITIES)


def _error(value, reference):
    return 100 * (value / reference - 1) if np.isfinite(reference) and reference != 0 else np.nan


def device_shares(run):
    """Per cent of the input (drop energy + gravity work) that the numerical devices took by
    the end of a run: artificial viscosity and hourglass control."""
    def last(name):  # the last recorded value (NaN after an early stop)
        values = run[name].values
        values = values[np.isfinite(values)]
        return values[-1] if len(values) else np.nan

    work = float(run.drop_energy) + last("gravity_work")
    return {"viscosity_share_percent": -100 * last("viscous_work") / work,
            "hourglass_share_percent": -100 * last("hourglass_work") / work}


def comparison_table(study, measurements, reduced=None, published=None):
    """One row per drop and quantity (``COMPARED``): measured mean, smallest and largest single
    test, SPH at each spacing (column ``sph_dx<mm>``) and its error, the finest spacing's error,
    ``converged``, the finest run's viscosity and hourglass shares of the input, the 2DOF value
    and error, and each published model's value and error."""
    rows = []
    spacings = sorted(study.spacing.values)
    for sp in study.specimen.values:
        for h in study.drop_height.values:
            runs = study.sel(specimen=sp, drop_height=h)
            peaks = runs.peak_midspan_displacement.sel(spacing=spacings).values
            converged = (len(spacings) > 1 and np.isfinite(peaks[:2]).all()
                         and abs(peaks[0] / peaks[1] - 1) <= CONVERGED)
            for var, unit, scale in COMPARED:
                sim = SIMULATED_AS.get(var, var)
                mean, source = measured(measurements, str(sp), float(h), var)
                if var != sim and source is None:  # a second reference only where the tests give it
                    continue
                tests = measured_samples(measurements, str(sp), float(h), var) * scale
                row = {"specimen": str(sp), "drop_height_m": float(h), "quantity": var, "unit": unit,
                       "measured_mean": mean * scale, "measured_min": tests.min() if len(tests) else np.nan,
                       "measured_max": tests.max() if len(tests) else np.nan, "tests": len(tests)}
                for dx in spacings[::-1]:
                    row[f"sph_dx{dx * 1e3:g}mm"] = float(runs[sim].sel(spacing=dx)) * scale
                fine = float(runs[sim].sel(spacing=spacings[0])) * scale
                row.update(sph_error_percent=_error(fine, mean * scale), converged=bool(converged),
                           **device_shares(runs.sel(spacing=spacings[0])))
                if reduced is not None and var in reduced:  # the 2DOF residual is at rest: method 2 only
                    v = float(reduced[var].sel(specimen=sp, drop_height=h)) * scale
                    row.update({"2dof": v, "2dof_error_percent": _error(v, mean * scale)})
                if published is not None:
                    sel = published[(published.specimen == str(sp)) & np.isclose(published.drop_height.astype(float), float(h))
                                    & (published.quantity == var)]
                    for r in sel.itertuples():
                        row[r.model] = r.si_value * scale
                        row[f"{r.model} error_percent"] = _error(r.si_value * scale, mean * scale)
                row["source"] = source or ""
                rows.append(row)
    return pd.DataFrame(rows)


def write_comparison(table, md_path, csv_path, title):
    """The comparison as CSV and as Markdown: one table per quantity, drops as rows."""
    table.to_csv(csv_path, index=False, float_format="%.6g")
    parts = [f"# {title}: against the measured tests\n",
             f"Errors in per cent of the measured mean. `converged`: the SPH peak deflection changes by at most "
             f"{CONVERGED:.0%} between the two finest spacings; the SPH error is that of the finest.\n"]
    for var, unit, _ in COMPARED:
        sub = table[table.quantity == var].drop(columns=["quantity", "source"]).dropna(axis=1, how="all")
        parts.append(f"## {var} ({unit})\n\n" + (sub.to_markdown(index=False, floatfmt=".3g") if len(sub) else "none") + "\n")
    with open(md_path, "w") as fh:
        fh.write("\n".join(parts))
