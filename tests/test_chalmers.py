"""The Chalmers 2018 validation inputs: the beam and striker as config, the measured tables,
like-for-like measurements and the comparison machinery."""

from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml
from numpy.testing import assert_allclose

from sphrc.config import ConfigError, load_yaml
from sphrc.contact import _round_contact
from sphrc.impact import ImpactSimulation
from sphrc.specimen import BAR_KIND, STIRRUP_KIND, build_specimen, load_specimen
from sphrc.study import load_histories, load_measurements, measured, measured_like, measured_samples

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "resources/experiments/chalmers-2018"
MATERIALS = load_yaml(ROOT / "resources/materials_chalmers2018.yaml")["materials"]


@pytest.mark.parametrize("dx", [0.01, 0.014, 0.02])
def test_beam_builds_with_exact_bars_and_no_stirrups(dx):
    """Four corner bars of 6 mm (pi 6^2 / 4 = 28.27 mm^2 each, to round-off), two in the quarter
    model, at the measured depths; no stirrup; mass within 1 % of geometry x density."""
    spec = load_specimen(ROOT / "resources/specimens/Chalmers-10kg.yaml")
    m = build_specimen(spec, MATERIALS, dx, "quarter")
    bars = [b for b in m.bars if b["kind"] == BAR_KIND]
    assert len(bars) == 2 and not any(b["kind"] == STIRRUP_KIND for b in m.bars)
    for b in bars:
        assert_allclose(b["area"], np.pi * 0.006 ** 2 / 4, rtol=1e-12)
        sel = m.bar == m.bars.index(b)
        assert_allclose(m.vol[sel].sum(), b["area"] * (0.59 - 0.02), rtol=1e-9)
        assert_allclose(m.X[sel, 1], 0.03, atol=1e-12)
    assert_allclose(sorted(b["z"] for b in bars), [0.0228, 0.1 - 0.02267], atol=1e-12)
    assert abs(m.mass.sum() / m.nominal_mass() - 1) < 0.01


@pytest.mark.parametrize("change, message", [
    ({"longitudinal_bars": [{"face": "top", "count": 2, "size": "D10", "diameter": 0.006, "axis_depth": 0.02}]},
     "exactly one of 'size'"),
    ({"longitudinal_bars": [{"face": "top", "count": 2, "size": "D7", "axis_depth": 0.02}]},
     "'longitudinal_bars.0.size' = 'D7' is not allowed"),
    ({"longitudinal_bars": [{"face": "top", "count": 2, "diameter": 0.006, "axis_depth": 0.02}]},
     "lacks 'material'"),
    ({"striker": {"mass": 10.0, "tip_radius": 0.03, "diameter": 0.08}}, "'striker.diameter' = 0.08"),
])
def test_bad_bars_and_striker_are_named(change, message):
    spec = {**load_yaml(ROOT / "resources/specimens/Chalmers-10kg.yaml"), **change}
    with pytest.raises(ConfigError, match=message):
        load_specimen(spec)


def test_cap_contact_uses_the_rim_beyond_the_cap():
    """A particle beside a striker's spherical cap (R = 0.2 m, cylinder radius 0.04 m) is pushed
    from the rim circle, not from the (absent) rest of the sphere; one below the cap from the
    sphere. Penetrations by hand: r_p - distance to the rim; R + r_p - distance to the centre."""
    R, rim, dx = 0.2, 0.04, 0.01
    depth = np.sqrt(R ** 2 - rim ** 2)
    centre = np.array([0.0, 0.0, 1.0])
    rim_point = centre + [rim, 0.0, -depth]
    x = np.array([rim_point + [0.003, 0.0, -0.001], centre + [0.0, 0.0, -R - 0.002]])
    f = np.zeros((2, 3))
    _round_contact(x, np.zeros((2, 3)), np.full(2, dx), dx / 2, centre, np.zeros(3), R, rim, 0.0, 1.0, f)
    e = x[0] - rim_point
    assert_allclose(f[0], dx * (dx / 2 - np.linalg.norm(e)) * e / np.linalg.norm(e), rtol=1e-12)
    assert_allclose(f[1], [0.0, 0.0, -dx * (R + dx / 2 - (R + 0.002))], rtol=1e-12, atol=1e-15)
    g = np.zeros((2, 3))  # a full sphere pushes the first particle too, from its centre
    _round_contact(x[:1], np.zeros((1, 3)), np.full(1, dx), dx / 2, centre, np.zeros(3), R, np.inf, 0.0, 1.0, g[:1])
    assert np.linalg.norm(g[0]) > np.linalg.norm(f[0])


def _lift(tmp_path, uplift_restraint):
    spec = load_yaml(ROOT / "resources/specimens/Chalmers-20kg.yaml")
    spec["supports"]["uplift_restraint"] = uplift_restraint
    path = tmp_path / f"beam-{uplift_restraint}.yaml"
    path.write_text(yaml.safe_dump(spec))
    sim = ImpactSimulation({"specimen": str(path), "materials": str(ROOT / "resources/materials_chalmers2018.yaml"),
                            "drop_height": 5.0, "impact_speed": 9.9, "spacing": 0.025,
                            "time": {"end": 0.002, "output_interval": 1e-4}})
    sim.run(progress=False)
    ds = sim.to_dataset()
    return float(ds.probe_displacement.sel(probe="support_mid_height", component="z").max()), float(ds.support_reaction.min())


def test_supports_free_to_lift_let_the_beam_lift_off(tmp_path):
    """Struck at mid-span, the beam's ends swing up in the first 2 ms: free supports let the
    point above the support rise by millimetres and never pull (reaction >= 0); hold-down
    rollers keep it within a particle's contact overlap and pull it down (reaction < 0)."""
    free_lift, free_min = _lift(tmp_path, False)
    held_lift, held_min = _lift(tmp_path, True)
    assert free_lift > 5e-4 and free_min >= 0.0
    assert held_lift < free_lift / 5 and held_min < 0.0


def test_measured_tables_validate_and_means_agree_with_the_beams():
    """Every value has a source; each printed series mean of deflection agrees with the mean
    of its three beams to the printed 0.1 mm (+ rounding), and the Series-4 force mean is the
    beams' mean (the printed 81.1 kN is a misprint, kept in the comment)."""
    df = load_measurements(DATA / "measurements.csv")
    assert (df.source.notna() | df.value.isna()).all()
    for sp, h in [("Chalmers-10kg", 2.5), ("Chalmers-10kg", 5.0), ("Chalmers-20kg", 2.5), ("Chalmers-20kg", 5.0)]:
        for q in ("peak_midspan_displacement", "residual_midspan_displacement"):
            beams = measured_samples(df, sp, h, q)
            assert len(beams) == 3
            assert abs(measured(df, sp, h, q)[0] - beams.mean()) <= 0.1e-3
    assert_allclose(measured(df, "Chalmers-20kg", 5.0, "peak_impact_force")[0], 107.5e3, atol=50)
    assert "81.1 kN" in (DATA / "measurements.csv").read_text()
    hist = load_histories(DATA / "dic_histories.csv")
    assert set(hist.specimen) == {"Chalmers-10kg", "Chalmers-20kg"} and len(hist) == 24


def _decelerating_weight(F0=1e5, tau=2e-3, m=20.0, v0=9.9, dt=1e-6):
    t = np.arange(0.0, 4 * tau, dt)
    dv = np.where(t < tau, F0 * tau / (np.pi * m) * (1 - np.cos(np.pi * t / tau)), 2 * F0 * tau / (np.pi * m))
    data = {"striker_velocity": ("time", v0 - dv), "midspan_displacement": ("time", 0 * t),
            "impact_force": ("time", np.where(t < tau, F0 * np.sin(np.pi * t / tau), 0.0), {"units": "N"})}
    return xr.Dataset(data, coords={"time": t}, attrs={"striker_mass_kg": m})


def test_weight_deceleration_sampled_like_a_camera():
    """A half-sine force F0 sin(pi t / tau) on the weight, its velocity sampled every Delta and
    differentiated by central differences: the frame at tau / 2 reads F0 sinc(pi Delta / tau)
    (0.9003 F0 at Delta = tau / 4); a fine sampling reads F0."""
    ds = _decelerating_weight()
    _, coarse = measured_like(ds, {"force": "weight_deceleration", "frame_interval": 0.5e-3})
    _, fine = measured_like(ds, {"force": "weight_deceleration", "frame_interval": 1e-5})
    x = np.pi / 4
    assert_allclose(float(coarse.max()), 1e5 * np.sin(x) / x, rtol=1e-3)
    assert_allclose(float(fine.max()), 1e5, rtol=1e-3)
    w, f = measured_like(ds)  # the default: contact force, bottom face
    assert f.identical(ds.impact_force) and w.identical(ds.midspan_displacement)


def test_comparison_errors_on_synthetic_data(tmp_path):
    """The summary's error against the series mean, from a scratch table with a sample column:
    a simulated 20 mm peak against beams of 24 / 25 / 26 mm and a mean row of 25 mm is -20 %."""
    from test_study import study  # the synthetic study of the study tests

    from sphrc.study import summary_table
    from sphrc.validation import comparison_table, load_published, write_comparison

    path = tmp_path / "m.csv"
    rows = ["specimen,drop_height,sample,quantity,value,unit,source"]
    rows += [f"S1616,1.2,{b},peak_midspan_displacement,{v},mm,test" for b, v in (("1", 24), ("mean", 25), ("2", 25), ("3", 26))]
    path.write_text("\n".join(rows) + "\n")
    _, comparisons = summary_table(study(), load_measurements(path))
    row = comparisons[(comparisons.specimen == "S1616") & (comparisons.drop_height_m == 1.2)
                      & (comparisons.quantity == "peak_midspan_displacement")].iloc[0]
    assert_allclose([row.simulated, row.measured, row.difference_percent], [20.0, 25.0, -20.0])
    assert_allclose(measured_samples(load_measurements(path), "S1616", 1.2, "peak_midspan_displacement"),
                    [0.024, 0.025, 0.026])
    # the validation table: two spacings with the same synthetic peak (converged), a published
    # model at 30 mm (+20 %)
    published = tmp_path / "p.csv"
    published.write_text("specimen,drop_height,model,quantity,value,unit,source\n"
                         "S1616,1.2,model A,peak_midspan_displacement,30,mm,test\n")
    table = comparison_table(study(spacings=(0.025, 0.0125)), load_measurements(path), None, load_published(published))
    row = table[(table.specimen == "S1616") & (table.drop_height_m == 1.2)
                & (table.quantity == "peak_midspan_displacement")].iloc[0]
    assert_allclose([row.measured_mean, row.measured_min, row.measured_max, row.tests], [25, 24, 26, 3])
    assert_allclose([row["sph_dx12.5mm"], row.sph_error_percent, row["model A"], row["model A error_percent"]],
                    [20.0, -20.0, 30.0, 20.0])
    assert row.converged
    # the method-1 residual (a record mean) is compared with the simulated residual under its
    # own name: a measured 8 mm against the synthetic residual r gives 100 (r / 8 - 1) %
    path.write_text(path.read_text() + "S1616,1.2,mean,residual_record_mean_displacement,8,mm,test\n")
    both = comparison_table(study(spacings=(0.025, 0.0125)), load_measurements(path))
    rows = both[(both.specimen == "S1616") & (both.drop_height_m == 1.2)].set_index("quantity")
    r = rows.loc["residual_midspan_displacement", "sph_dx12.5mm"]
    assert np.isfinite(r) and r > 0
    assert_allclose([rows.loc["residual_record_mean_displacement", "sph_dx12.5mm"],
                     rows.loc["residual_record_mean_displacement", "sph_error_percent"]], [r, 100 * (r / 8 - 1)])
    assert "residual_record_mean_displacement" not in set(table.quantity)  # no such measured value there
    from sphrc.study_plots import plot_comparison
    plot_comparison(both, tmp_path / "c.png", tmp_path / "c.pdf")  # the record mean beside the residual
    assert (tmp_path / "c.png").stat().st_size > 0
    write_comparison(table, tmp_path / "c.md", tmp_path / "c.csv", "test")
    assert "model A" in (tmp_path / "c.md").read_text()


def test_sensitivity_figure(tmp_path):
    """The sensitivity figure draws one pair of bars per variant: the synthetic runs are equal,
    so every change is 0 %."""
    import matplotlib.image

    from test_study import study

    from sphrc.study_plots import plot_sensitivity

    png = tmp_path / "s.png"
    plot_sensitivity(study(), "S1616", png, tmp_path / "s.pdf")
    assert matplotlib.image.imread(png).std() > 0.01 and (tmp_path / "s.pdf").read_bytes()[:4] == b"%PDF"


def test_a_specimen_names_its_bond_law_and_an_unknown_one_is_refused():
    """The bond-law variants of the sensitivity study: without a ``bond`` key a specimen gets
    the materials file's ``bond``; with one, the named entry of ``bond_laws`` (MC2010 Table
    6.1-1, all other bond conditions: tau_max 1.25 sqrt(f_ck), s1 1.8 mm, s2 3.6 mm), and the
    members built from it carry that law; a name the file lacks stops with the key and the names
    it has."""
    from sphrc.bond import BP_LAW, BP_S1, BP_TMAX, ELASTIC_BOND, FIB2010
    from sphrc.impact import bond_law

    mats = load_yaml(ROOT / "resources/materials_chalmers2018_sensitivity.yaml")
    folder = ROOT / "resources/specimens/chalmers-sensitivity"
    assert bond_law(mats, load_specimen(folder / "S-base.yaml"))["tau_max_factor"] == 2.5
    other = bond_law(mats, load_specimen(folder / "S-bond-other.yaml"))
    assert (other["tau_max_factor"], other["s1"], other["s2"]) == (1.25, 1.8e-3, 3.6e-3)
    rows = {}
    for name in ("S-base", "S-bond-perfect", "S-bond-other"):
        sim = ImpactSimulation({"specimen": str(folder / f"{name}.yaml"),
                                "materials": str(ROOT / "resources/materials_chalmers2018_sensitivity.yaml"),
                                "drop_height": 5.0, "spacing": 0.025, "time": {"end": 1e-4, "output_interval": 1e-4}})
        rows[name] = sim.members.bond_params[0]
    assert rows["S-base"][BP_LAW] == FIB2010 and rows["S-bond-perfect"][BP_LAW] == ELASTIC_BOND
    assert rows["S-bond-other"][BP_TMAX] == pytest.approx(0.5 * rows["S-base"][BP_TMAX], rel=1e-12)
    assert rows["S-bond-other"][BP_S1] == pytest.approx(1.8 * rows["S-base"][BP_S1], rel=1e-12)
    spec = load_specimen(folder / "S-base.yaml")
    spec["bond"] = "splitting"
    with pytest.raises(ConfigError, match=r"'bond' = 'splitting' is not allowed: .* \['fib2010_other_bond', 'perfect_bond'\]"):
        bond_law(mats, spec)


def test_rate_effects_false_turns_every_materials_rate_effects_off():
    """An impact case with ``rate_effects: false`` (a quasi-static test) runs every concrete and
    steel of its materials file without strain-rate factors, whatever the file says; by
    default the file's settings hold (here: all on)."""
    from sphrc.state import P_CRATE, P_SRATE, P_TRATE

    flags = {}
    for rates in (True, False):
        sim = ImpactSimulation({"specimen": str(ROOT / "resources/specimens/Chalmers-10kg.yaml"),
                                "materials": str(ROOT / "resources/materials_chalmers2018.yaml"),
                                "loading": "displacement_control", "rate_effects": rates, "spacing": 0.025,
                                "time": {"end": 1e-4, "output_interval": 1e-4}})
        prm = sim.materials.params
        flags[rates] = (prm[0, P_CRATE], prm[0, P_TRATE], prm[1, P_SRATE])
    assert flags[True] == (1.0, 1.0, 1.0) and flags[False] == (0.0, 0.0, 0.0)
