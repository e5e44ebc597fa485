"""Study post-processing against analytic signals; aggregation; experiment tables; figures."""

import re
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest
import xarray as xr
import yaml
from numpy.testing import assert_allclose

from sphrc.config import ConfigError
from sphrc.run_output import HISTORIES, MEASURED_FROM, RunOutputError
from sphrc.study import aggregate, load_histories, load_measurements, postprocess_run, summary_table, write_summary
from sphrc.study_plots import _overlay, face_view

ROOT = Path(__file__).resolve().parents[1]
T_PEAK, W_PEAK, W_RES, TAU, F0 = 0.008, 0.020, 0.012, 0.004, 2.0e5


def synthetic_run(specimen="S1616", height=1.2, dx=0.025, end=0.04, dt=1e-5, status="complete"):
    """A run whose measurements are known in closed form: the deflection rises as a half sine
    to W_PEAK at T_PEAK, falls to W_RES and then oscillates about it with whole periods in the
    last 10 ms; the contact force is a half sine F0 sin(pi t / TAU) (impulse 2 F0 TAU / pi)."""
    t = np.arange(int(round(end / dt)) + 1) * dt
    w = np.where(t < T_PEAK, W_PEAK * np.sin(np.pi * t / (2 * T_PEAK)),
                 W_RES + (W_PEAK - W_RES) * np.cos(np.pi * np.minimum(t - T_PEAK, 0.004) / 0.008))
    w = np.where(t > T_PEAK + 0.004, W_RES + 5e-4 * np.sin(2 * np.pi * (t - T_PEAK - 0.004) / 0.002), w)
    f = np.where(t < TAU, F0 * np.sin(np.pi * t / TAU), 0.0)
    # every declared history (run_output), zero unless set here
    data = {name: ("time", np.zeros_like(t), {"units": units, "long_name": name})
            for name, units in {**HISTORIES, **MEASURED_FROM}.items()}
    data["midspan_displacement"] = ("time", w, {"units": "m", "long_name": "mid-span deflection"})
    data["impact_force"] = ("time", f, {"units": "N", "long_name": "contact force"})
    data["striker_impulse"] = ("time", np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * dt)]),
                               {"units": "N s", "long_name": "contact impulse"})
    data["support_reaction"] = ("time", 0.5 * f, {"units": "N", "long_name": "reaction"})
    attrs = {"specimen": specimen, "drop_height_m": height, "spacing_m": dx, "status": status,
             "impact_speed_m_s": np.sqrt(2 * 9.81 * height), "drop_energy_J": 400 * 9.81 * height,
             "striker_mass_kg": 400.0, "rigid_plastic_deflection_m": 0.05, "static_collapse_load_N": 1e5,
             "particles": 100, "steps": 10, "wall_time_s": 1.0, "pair_interactions": 5000}
    return xr.Dataset(data, coords={"time": ("time", t, {"units": "s"})}, attrs=attrs)


def test_measurements_of_analytic_signals():
    # peak, its time, residual (mean over the last 10 ms of whole oscillation periods),
    # impulse of a half sine (2 F0 tau / pi): sampled at 1e-5 s the trapezoidal impulse and the
    # sampled peak time are exact to 1e-5 relative / one sample
    ds = postprocess_run(synthetic_run(), end=0.04, interval=1e-4, residual_window=0.01)
    assert_allclose(float(ds.peak_midspan_displacement), W_PEAK, rtol=1e-6)
    assert_allclose(float(ds.time_to_peak_displacement), T_PEAK, atol=1e-5)
    assert_allclose(float(ds.residual_midspan_displacement), W_RES, rtol=1e-3)
    assert_allclose(float(ds.residual_oscillation), 5e-4, rtol=1e-3)
    assert_allclose(float(ds.impact_impulse), 2 * F0 * TAU / np.pi, rtol=1e-5)
    assert_allclose(float(ds.peak_impact_force), F0, rtol=1e-6)
    assert ds.sizes["time"] == 401 and all("units" in ds[v].attrs for v in ds.data_vars)
    assert float(ds.peak_reached) == 1.0
    rising = postprocess_run(synthetic_run().isel(time=slice(0, 501)), end=0.04, interval=1e-4, residual_window=0.01)
    assert float(rising.peak_reached) == 0.0  # cut at 5 ms, before the 8 ms peak
    # a record twice the window whose window starts before the peak has no residual: cut at
    # 15 ms, the 7.5 ms window would hold the 8 ms peak and the fall from it; cut at 18 ms,
    # the 9 ms window starts after the peak and the residual is read (the fall ends at 12 ms)
    early = postprocess_run(synthetic_run().isel(time=slice(0, 1501)), end=0.04, interval=1e-4,
                            residual_window=0.0075)
    assert np.isnan(float(early.residual_midspan_displacement))
    late = postprocess_run(synthetic_run().isel(time=slice(0, 1801)), end=0.04, interval=1e-4,
                           residual_window=0.009)
    assert np.isfinite(float(late.residual_midspan_displacement))


@pytest.mark.parametrize("breach,expect", [
    (lambda ds: ds.drop_vars("striker_impulse"), "no variable 'striker_impulse'"),
    (lambda ds: ds.assign(midspan_displacement=ds.midspan_displacement.assign_attrs(units="mm")),
     "'midspan_displacement' has units 'mm', not 'm'"),
    (lambda ds: _without_attr(ds, "steps"), "no attribute 'steps'"),
])
def test_a_run_without_the_declared_output_is_refused_by_name(breach, expect):
    # the run-output contract (run_output.py): the synthetic run satisfies it; a run that lacks
    # a variable, has other units or lacks an attribute is refused before any processing
    postprocess_run(synthetic_run(), end=0.04, interval=1e-4, residual_window=0.01)
    with pytest.raises(RunOutputError, match=re.escape(expect)):
        postprocess_run(breach(synthetic_run()), end=0.04, interval=1e-4, residual_window=0.01)


def _without_attr(ds, name):
    ds = ds.copy()
    del ds.attrs[name]
    return ds


def test_an_early_stop_gives_nan_after_it_and_no_residual():
    run = synthetic_run(status="unstable: ...").isel(time=slice(0, 2001))  # stops at 20 ms
    ds = postprocess_run(run, end=0.04, interval=1e-4, residual_window=0.01)
    w = ds.midspan_displacement.values
    assert np.isfinite(w[ds.time.values <= 0.02]).all() and np.isnan(w[ds.time.values > 0.02 + 1e-9]).all()
    assert np.isnan(float(ds.residual_midspan_displacement)) and float(ds.complete) == 0.0


def study(heights=(0.3, 1.2), specimens=("S1616", "S1322"), spacings=(0.025,)):
    runs = [postprocess_run(synthetic_run(s, h, dx), 0.04, 1e-4, 0.01)
            for s in specimens for h in heights for dx in spacings]
    return aggregate(runs)


def test_aggregate_dimensions_order_and_units():
    ds = study(spacings=(0.025, 0.0125))
    assert dict(ds.sizes) == {"specimen": 2, "drop_height": 2, "spacing": 2, "time": 401}
    assert list(ds.specimen.values) == ["S1616", "S1322"]  # the study's order, not sorted
    assert ds.midspan_displacement.dims == ("specimen", "drop_height", "spacing", "time")
    for name in list(ds.data_vars) + ["drop_height", "spacing", "time"]:
        assert "units" in ds[name].attrs, name


def test_aggregate_refuses_an_incomplete_grid():
    runs = [postprocess_run(synthetic_run(s, h), 0.04, 1e-4, 0.01) for s, h in
            [("S1616", 0.3), ("S1616", 1.2), ("S1322", 0.3)]]
    with pytest.raises(ValueError):
        aggregate(runs)


@pytest.mark.parametrize("folder", ["", "chalmers-2018"])
def test_shipped_experiment_tables_have_a_source_for_every_value(folder):
    # the loader refuses a value without a source, so loading is the check; that it sees
    # values at all is asserted too (the Fujikake table holds only the set-up: mass, speed)
    path = ROOT / "resources" / "experiments" / folder
    m = load_measurements(path / "measurements.csv")
    with_value = m[m.value.notna()]
    assert len(with_value) >= 4 and (with_value.source.str.strip().str.len() > 0).all()
    h = load_histories(path / ("histories.csv" if not folder else "dic_histories.csv"))
    assert list(h.columns[:7]) == ["specimen", "drop_height", "quantity", "time_ms", "value", "unit", "source"]
    assert len(h) == 0 if not folder else len(h) == 24


@pytest.mark.parametrize("row, message", [
    ("S1616,1.2,peak_midspan_displacement,30,inch,Fig. 9", "column 'unit' = 'inch' is not allowed"),
    ("S1616,1.2,peak_deflection,30,mm,Fig. 9", "column 'quantity' = 'peak_deflection' is not allowed"),
    ("S1616,1.2,peak_midspan_displacement,30,mm,", "a value needs a 'source'"),
])
def test_bad_measurement_rows_are_named(tmp_path, row, message):
    path = tmp_path / "m.csv"
    path.write_text("specimen,drop_height,quantity,value,unit,source\n" + row + "\n")
    with pytest.raises(ConfigError, match="row 2") as err:
        load_measurements(path)
    assert message in str(err.value)


def test_summary_compares_where_a_value_exists(tmp_path):
    # a made-up measured value in a scratch table (not project data): 25 mm peak for S1616 at
    # 1.2 m; the synthetic peak is 20 mm, so the difference is -20 %
    path = tmp_path / "m.csv"
    path.write_text("specimen,drop_height,quantity,value,unit,source\n"
                    "S1616,1.2,peak_midspan_displacement,25,mm,test value\n")
    runs, comparisons = summary_table(study(), load_measurements(path))
    row = comparisons[(comparisons.specimen == "S1616") & (comparisons.drop_height_m == 1.2)
                      & (comparisons.quantity == "peak_midspan_displacement")].iloc[0]
    assert_allclose([row.simulated, row.measured, row.difference_percent], [20.0, 25.0, -20.0])
    assert comparisons.measured.notna().sum() == 1
    assert "peak_midspan_displacement" not in runs.no_measured_value[(runs.specimen == "S1616") & (runs.drop_height_m == 1.2)].iloc[0]
    write_summary(runs, comparisons, tmp_path / "s.csv", tmp_path / "s.md", "test")
    csv = pd.read_csv(tmp_path / "s.csv")
    assert len(csv) == 4 and "measured_peak_midspan_displacement_mm" in csv.columns
    text = (tmp_path / "s.md").read_text()
    assert "test value" in text and "Comparisons without a measured value" in text


def test_overlay_draws_digitised_history(tmp_path):
    path = tmp_path / "h.csv"
    path.write_text("specimen,drop_height,quantity,time_ms,value,unit,source\n"
                    "S1616,1.2,midspan_displacement,1.0,5.0,mm,test\nS1616,1.2,midspan_displacement,2.0,9.0,mm,test\n")
    fig, ax = plt.subplots()
    assert _overlay(ax, load_histories(path), "S1616", 1.2, "midspan_displacement", 1e3, "C0") == 2
    line = ax.lines[0]
    assert_allclose(line.get_xdata(), [1.0, 2.0])
    assert_allclose(line.get_ydata(), [5.0, 9.0])
    assert _overlay(ax, load_histories(path), "S1322", 1.2, "midspan_displacement", 1e3, "C0") == 0
    plt.close(fig)


def test_face_view_mirrors_the_quarter_model():
    # a 4 x 2 x 3 lattice with damage only at the particle nearest mid-span on the face
    X = np.array([[x, y, z] for x in (0.5, 1.5, 2.5, 3.5) for y in (0.5, 1.5) for z in (0.5, 1.5, 2.5)])
    n = len(X)
    damage = np.zeros((n, 3))
    damage[(X[:, 0] == 0.5) & (X[:, 1] == 1.5) & (X[:, 2] == 0.5), 1] = 0.7
    run = xr.Dataset({"reference_position": (("particle", "component"), X),
                      "displacement": (("particle", "component"), np.zeros((n, 3))),
                      "material_index": ("particle", np.zeros(n, int)),
                      "damage": (("particle", "crack"), damage),
                      "crack_opening": (("particle", "crack"), 1e-4 * damage),
                      "volumetric_plastic_strain": ("particle", -X[:, 1] * 1e-3)}, attrs={"model": "quarter"})
    g = face_view(run)
    assert g["x"].shape == (3, 8)
    assert_allclose(g["x"][0], [-3.5, -2.5, -1.5, -0.5, 0.5, 1.5, 2.5, 3.5])
    assert_allclose(g["damage"][0, [3, 4]], 0.7)
    assert g["damage"].sum() == pytest.approx(1.4)
    assert_allclose(g["crack_opening"], 1e-4 * g["damage"])
    assert_allclose(g["compaction"], 1.5e-3)  # the largest through the width


def test_runtime_estimate_matches_the_built_model():
    # the resource request of a simulation job comes from estimate_cost (box / dx^3 particles,
    # end / (CFL h / c_max) steps); against the built model and its first time step it must be
    # within 25 % (the steel lines add particles, the contact limit can shorten dt)
    from sphrc.config import load_yaml
    from sphrc.impact import ImpactSimulation, load_impact_case
    from sphrc.study import estimate_cost, run_case

    study_cfg = {"model": "quarter", "snapshots": [], "solver": {}, "end_time": 0.01, "output_interval": 1e-4}
    case = load_impact_case(run_case(study_cfg, ROOT / "resources" / "specimens" / "S1616.yaml", 1.2, 0.025,
                                     ROOT / "resources" / "materials.yaml", name="estimate"))
    n, steps = estimate_cost(case, load_yaml(ROOT / "resources" / "materials.yaml")["materials"])
    sim = ImpactSimulation(case)
    sim.step()
    assert n == pytest.approx(sim.particles.n, rel=0.25)
    assert steps == pytest.approx(0.01 / sim.dt, rel=0.25)


def test_a_real_run_goes_through_postprocess_aggregate_and_summary(tmp_path):
    """The run-output contract: a drop-weight run made through the library (not the CLI)
    carries every attribute the study needs, so postprocess -> aggregate -> summary work on it
    (before, the summary failed on the CLI-only particles / steps / wall time)."""
    from sphrc.impact import ImpactSimulation

    case = {"specimen": str(ROOT / "resources/specimens/Chalmers-10kg.yaml"),
            "materials": str(ROOT / "resources/materials_chalmers2018.yaml"), "drop_height": 2.5,
            "spacing": 0.025, "time": {"end": 5e-4, "output_interval": 1e-4}}
    sim = ImpactSimulation(case)
    sim.run(progress=False)
    ds = sim.to_dataset()
    # the run records the materials it used, defaults filled in (the file alone could change)
    used = yaml.safe_load(ds.attrs["materials_config"])
    concrete = used["materials"]["concrete"]
    assert concrete["compressive_strength"] == 36.8e6 and concrete["cap_hardening"] == "compaction"  # the file's
    assert concrete["compaction_modulus"] > 0  # a default the code filled in
    assert "law" in used["bond"]
    post = postprocess_run(ds, 5e-4, 1e-4, 1e-4)
    for name in HISTORIES:
        assert name in post and np.isfinite(post[name].values).all(), name
    runs, _ = summary_table(aggregate([post]), load_measurements(ROOT / "resources/experiments/measurements.csv"))
    row = runs.iloc[0]
    assert row.particles == sim.particles.n and row.steps == sim.step_count and row.particle_steps_per_s > 0
