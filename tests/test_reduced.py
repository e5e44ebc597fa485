"""The 2DOF drop-weight model (sphrc.reduced) against closed forms and the Chalmers 2018
thesis' own 2DOF predictions."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose

from sphrc.config import ConfigError, load_yaml
from sphrc.impact import resolve_case_paths
from sphrc.reduced import Spring, TwoDOF, hertz_crushing_contact, run_case, solve, specimen_model, sweep
from sphrc.specimen import load_specimen

ROOT = Path(__file__).parents[1]
RIGID = Spring.bilinear(1e14, 1e12)  # a beam spring that does not move


def test_elastic_impact_on_a_linear_spring():
    """A weight m at v0 on a linear spring k against a rigid beam (SDOF, free vibration from an
    initial velocity): peak force v0 sqrt(k m), peak indentation v0 sqrt(m / k), contact time
    pi sqrt(m / k), impulse 2 m v0 (elastic rebound). At a hundredth of the stability limit
    the step is 0.45 % of the contact time, which bounds the sampled duration's error (1 %);
    the central-difference error (omega dt)^2 / 24 is 1e-5, so 0.5 % for the rest."""
    m, k, v0 = 10.0, 1e8, 5.0
    model = TwoDOF(m, 1e7, Spring(np.array([0.0, 1.0]), np.array([0.0, k]), np.array([k, k])), RIGID)
    res, hist = solve(model, v0, record_interval=1e-7, fraction=0.01)
    assert_allclose(res["peak_impact_force"], v0 * np.sqrt(k * m), rtol=5e-3)
    assert_allclose((hist[:, 1] - hist[:, 2]).max(), v0 * np.sqrt(m / k), rtol=5e-3)
    in_contact = hist[hist[:, 5] > 0, 0]
    assert_allclose(in_contact[-1] - in_contact[0], np.pi * np.sqrt(m / k), rtol=1e-2)
    assert_allclose(res["impact_impulse"], 2 * m * v0, rtol=5e-3)
    assert_allclose(hist[-1, 3], -v0, rtol=5e-3)  # rebounds at the impact speed


def test_hertz_loading_phase():
    """Elastic Hertz impact of a sphere (radius R) on a rigid beam (crushing pressure out of
    reach): delta_max = (15 m v0^2 / (16 E* sqrt(R)))^(2/5) and F_max = 4/3 E* sqrt(R)
    delta_max^1.5 (Johnson 1985, 11.1). The backbone is tabulated (24 points), so 1 %."""
    m, v0, R = 10.0, 1.0, 0.2
    contact = hertz_crushing_contact(R, R, 32.5e9, 0.2, 2e11, 0.3, crushing_pressure=1e9)
    E_star = 1 / (0.96 / 32.5e9 + 0.91 / 2e11)
    res, hist = solve(TwoDOF(m, 1e7, contact, RIGID), v0, record_interval=1e-6)
    d_max = (15 * m * v0 ** 2 / (16 * E_star * np.sqrt(R))) ** 0.4
    assert contact.displacement[-2] > d_max  # the elastic branch holds the whole loading
    assert_allclose((hist[:, 1] - hist[:, 2]).max(), d_max, rtol=1e-2)
    assert_allclose(res["peak_impact_force"], 4 / 3 * E_star * np.sqrt(R) * d_max ** 1.5, rtol=1e-2)


def test_crushing_plateau_and_sneddon_unloading():
    """Past the crushing indentation d_c = R (3 pi p / (4 E*))^2 the contact force is the
    bearing pressure p on the cap's area, F = p pi R delta; energy: m v0^2 / 2 = 2/5 F_c d_c +
    p pi R (delta_max^2 - d_c^2) / 2. Unloading is linear at Sneddon's 2 E* a, a = sqrt(R
    delta_max): the weight rebounds with the elastic energy F_max^2 / (2 k_u), and leaves a
    permanent dent delta_max - F_max / k_u. The plateau is exact in the table and its unloading
    stiffness interpolated to 0.2 %, so 0.5 %. (This test found the plateau tabulated as one
    segment, whose interpolated unloading stiffness was half of Sneddon's: rebound +35 %.)"""
    m, v0, R, p = 10.0, 5.0, 0.2, 120e6
    contact = hertz_crushing_contact(R, 0.04, 32.5e9, 0.2, 2e11, 0.3, crushing_pressure=p)
    E_star = 1 / (0.96 / 32.5e9 + 0.91 / 2e11)
    d_c = R * (3 * np.pi * p / (4 * E_star)) ** 2
    res, hist = solve(TwoDOF(m, 1e7, contact, RIGID), v0, record_interval=1e-7, fraction=0.05)
    d_max = np.sqrt(d_c ** 2 + 2 * (m * v0 ** 2 / 2 - 0.4 * p * np.pi * R * d_c ** 2) / (p * np.pi * R))
    assert 10 * d_c < d_max < contact.displacement[-1]  # well into the plateau, short of the rim
    indentation = hist[:, 1] - hist[:, 2]
    assert_allclose(indentation.max(), d_max, rtol=5e-3)
    F_max = p * np.pi * R * d_max
    assert_allclose(res["peak_impact_force"], F_max, rtol=5e-3)
    k_u = 2 * E_star * np.sqrt(R * d_max)
    v_rebound = F_max / np.sqrt(m * k_u)
    assert_allclose(-hist[-1, 3], v_rebound, rtol=5e-3)
    assert_allclose(res["impact_impulse"], m * (v0 + v_rebound), rtol=5e-3)
    separated = np.argmax(indentation) + np.argmax(hist[np.argmax(indentation):, 5] <= 0)
    assert_allclose(indentation[separated], d_max - F_max / k_u, rtol=5e-3)  # the dent at separation


def test_rigid_plastic_limit():
    """A massless, very stiff beam with resistance R absorbs the weight's energy in plastic
    work: u_max = m v0^2 / (2 R) + R / (2 k) (the last term the elastic part) and the residual
    u_max - R / k. The masses' ratio 1e-4 leaves 1e-4 of the energy in the beam: 1e-3."""
    m, v0, R, k = 10.0, 7.0, 1e4, 1e10
    model = TwoDOF(m, m * 1e-4, Spring.bilinear(1e11, 1e9), Spring.bilinear(k, R))
    res, _ = solve(model, v0)
    assert_allclose(res["peak_midspan_displacement"], m * v0 ** 2 / (2 * R) + R / (2 * k), rtol=1e-3)
    assert_allclose(res["residual_midspan_displacement"], res["peak_midspan_displacement"] - R / k, rtol=1e-6)


def test_momentum_exchange_is_a_plastic_collision():
    """A crushing contact (plateau F_p after 0.1 um, stiff unloading) on a free beam mass: the
    two move together at m1 v0 / (m1 + m2) once the relative motion stops, and the contact has
    dissipated the collision loss m1 m2 v0^2 / (2 (m1 + m2)) (plateau x indentation). The soft
    beam spring's impulse over the collision is below 1e-5 of the momentum: 0.5 %."""
    m1, m2, v0, Fp = 10.0, 8.0, 7.0, 2e4
    contact = Spring(np.array([0.0, 1e-7]), np.array([0.0, Fp]), np.array([Fp / 1e-7, Fp / 1e-7]))
    _, hist = solve(TwoDOF(m1, m2, contact, Spring.bilinear(1e3, 1e9)), v0, record_interval=1e-7, t_max=0.01)
    k = int(np.argmax(hist[:, 3] - hist[:, 4] <= 0))  # first sample without closing speed
    assert k > 0
    v_common = m1 * v0 / (m1 + m2)
    assert_allclose(hist[k, 3:5], [v_common, v_common], rtol=5e-3)
    assert_allclose(Fp * (hist[k, 1] - hist[k, 2]), m1 * m2 * v0 ** 2 / (2 * (m1 + m2)), rtol=5e-3)


def _thesis_model(row):
    m2 = row.beam_mass_factor * 2384 * 0.01 * 1.0
    return TwoDOF(float(row.drop_mass_kg), m2,
                  Spring.bilinear(row.contact_stiffness_MN_m * 1e6, row.contact_resistance_kN * 1e3),
                  Spring.bilinear(row.beam_stiffness_MN_m * 1e6, row.beam_resistance_kN * 1e3))


THESIS = pd.read_csv(ROOT / "resources/experiments/chalmers-2018/thesis_2dof.csv", comment="#")


@pytest.mark.parametrize("row", list(THESIS.itertuples()), ids=lambda r: f"{r.series}-{r.steel_strength_MPa}MPa")
def test_reproduces_the_thesis_2dof(row):
    """The Chalmers 2018 thesis' inputs (Table 7.4) give its Table 7.5 maxima and residuals
    within 3 % (the issue's tolerance; the thesis prints 0.1 mm). Our residual is the beam
    spring's plastic offset, u_max - R / k; the thesis' residuals sit 4.3 / 5.1 mm below its
    maxima against R / k = 4.7 / 5.6 mm, so its script defines or computes the residual
    slightly differently (not available to us): the residuals are 1-3 % lower than printed."""
    res, _ = solve(_thesis_model(row), np.sqrt(2 * 9.81 * row.drop_height_m))
    assert_allclose(res["peak_midspan_displacement"] * 1e3, row.max_midspan_deflection_mm, rtol=0.03)
    assert_allclose(res["residual_midspan_displacement"] * 1e3, row.residual_deflection_mm, rtol=0.03)
    # regression bound beside the acceptance tolerance: maxima measured 0.8-1.2 % above
    assert abs(res["peak_midspan_displacement"] * 1e3 / row.max_midspan_deflection_mm - 1) < 0.015


def test_time_step_converged():
    """Halving the step changes the Series-1 peak deflection by less than 0.1 % and the peak
    force (a 0.1 ms contact pulse) by less than 1 %."""
    model = _thesis_model(next(THESIS.itertuples()))
    coarse, _ = solve(model, 7.0, fraction=0.1)
    fine, _ = solve(model, 7.0, fraction=0.05)
    assert_allclose(coarse["peak_midspan_displacement"], fine["peak_midspan_displacement"], rtol=1e-3)
    assert_allclose(coarse["peak_impact_force"], fine["peak_impact_force"], rtol=1e-2)


def test_sweep_equals_single_runs():
    """The parallel sweep gives bit for bit the single runs' measurements."""
    model = _thesis_model(next(THESIS.itertuples()))
    masses, speeds = np.array([[10.0, 20.0]]), np.array([[7.0, 9.9]])
    out = sweep(model, masses, speeds)
    for j in range(2):
        model.m1 = masses[0, j]
        res, _ = solve(model, speeds[0, j])
        for name in out:
            assert out[name][0, j] == res[name], name


def test_specimen_model_from_the_section_analysis():
    """S1616's 2DOF inputs: the beam spring is bilinear with 48 EI / L^3 (EI = M_y / kappa_y)
    and 4 M_u / L less w L / 2; the equivalent mass 0.33 rho b d L (Biggs, plastic)."""
    spec = load_specimen(ROOT / "resources/specimens/S1616.yaml")
    materials = load_yaml(ROOT / "resources/materials.yaml")["materials"]
    model, derived = specimen_model(spec, materials, None, 9.81)
    L = spec["span"]
    assert_allclose(model.m2, 0.33 * 2400 * 0.15 * 0.25 * L)
    assert_allclose(model.beam.unloading[0], 48 * derived["flexural_rigidity_Nm2"] / L ** 3)
    assert_allclose(model.beam.force[-1], 4 * derived["plastic_moment_Nm"] / L - 2400 * 9.81 * 0.15 * 0.25 * L / 2)
    assert model.m1 == 400.0
    with pytest.raises(ConfigError, match="mass_factor"):
        specimen_model(spec, materials, {"mass_factor": 1.5}, 9.81)


def test_run_case_dataset(tmp_path):
    """An impact case runs through the 2DOF model: CF attributes on every variable, the
    measurements an SPH run has, the drop's momentum m v0 = impulse + weight's final momentum."""
    example = ROOT / "examples/impacts/S1616_H1.2_dx25.yaml"
    case = {**resolve_case_paths(load_yaml(example), example), "reduced": {"gravity": False}}
    ds = run_case(case)
    for name, var in ds.variables.items():
        assert "units" in var.attrs and "long_name" in var.attrs, name
    v0 = float(ds.impact_speed)
    assert_allclose(v0, np.sqrt(2 * 9.81 * 1.2))
    # weight's momentum change = contact impulse
    assert_allclose(400 * (v0 - float(ds.striker_velocity[-1])), float(ds.impact_impulse), rtol=2e-3)
    assert 0 < float(ds.residual_midspan_displacement) < float(ds.peak_midspan_displacement)
