"""Drop-weight model of the Fujikake tests at the coarse CI resolution."""

from pathlib import Path

import numpy as np
import pytest
import yaml
from numpy.testing import assert_allclose

from sphrc.config import load_yaml
from sphrc.impact import ImpactSimulation, resolve_case_paths
from sphrc.rebar import bar_section

pytestmark = pytest.mark.slow  # drop-weight runs of S1616 (minutes)

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "examples" / "impacts" / "S1616_H1.2_dx25.yaml"


def impact_case(**over):
    case = resolve_case_paths(load_yaml(CASE), CASE)  # absolute paths (CASE is absolute)
    case.update(over)
    return case


ON_S1616_WORKER = pytest.mark.xdist_group("s1616")  # its tests on one worker: the fixture runs once


@pytest.fixture(scope="module")
def s1616():
    # the example case up to just past its peak (16.4 ms at this spacing) instead of 30 ms
    sim = ImpactSimulation(impact_case(snapshots=[0.005, 0.01, 0.015], time={"end": 0.017, "output_interval": 1e-4}))
    sim.run(progress=False)
    return sim, sim.to_dataset()


@ON_S1616_WORKER
def test_energy_balance_s1616_1p2m(s1616):
    # acceptance: the energy balance error stays under 5 % of the input energy (the striker's
    # kinetic energy plus the work of gravity)
    sim, ds = s1616
    e_in = float(ds.kinetic_energy[0] + ds.gravity_work.max())
    assert float(np.abs(ds.energy_error).max()) < 0.05 * e_in
    # regression bound beside the acceptance: drop-weight runs measure 4e-6 to 3e-5
    assert float(np.abs(ds.energy_error).max()) < 3e-4 * e_in
    # the budget is made of real terms: plastic work and damage dissipation both occur
    assert float(ds.plastic_work[-1]) > 0 and float(ds.damage_dissipation[-1]) > 0


@ON_S1616_WORKER
def test_the_viscous_work_map_of_a_quarter_model_adds_up(s1616):
    # the per-particle viscous work (pair halves, image pairs across the symmetry planes
    # included) sums to the modelled quarter's viscous work: the history is the whole beam's,
    # whole_beam_factor (4) times it (1 %, the map's time integration, see test_energy.py;
    # measured 0.6 %); no particle gains energy from it
    sim, ds = s1616
    per_particle = ds.particle_viscous_work.values
    assert_allclose(ds.attrs["whole_beam_factor"] * per_particle.sum(), float(ds.viscous_work[-1]), rtol=0.01)
    assert per_particle.max() <= 0.0 and per_particle.sum() < 0.0


@ON_S1616_WORKER
def test_peak_displacement_reported_with_rigid_plastic_estimate(s1616):
    # acceptance: the run completes; the peak mid-span deflection is finite and positive and is
    # reported beside the rigid-plastic estimate m g H / (4 M_p / L) from the section analysis.
    # Not a validation: the two agree within a factor of 3 (measured 35 mm vs 47 mm).
    sim, ds = s1616
    peak = ds.attrs["peak_midspan_displacement_m"]
    estimate = ds.attrs["rigid_plastic_deflection_m"]
    assert np.isfinite(peak) and peak > 0
    assert estimate > 0 and 1 / 3 < peak / estimate < 3
    assert ds.attrs["static_collapse_load_N"] == pytest.approx(4 * ds.attrs["section_plastic_moment_Nm"] / 1.4)
    assert ds.snapshot.size == 3 and ds.snapshot_damage.shape[1] == sim.particles.n


@ON_S1616_WORKER
def test_impulse_equals_striker_momentum_change(s1616):
    # acceptance: int F dt = momentum change of the striker (with gravity), whole beam, 1 %
    sim, ds = s1616
    m, g = 400.0, 9.81
    t = float(ds.time[-1])
    impulse = -float(ds.wall_impulse.sel(wall="striker", component="z")[-1])  # upwards on the striker
    change = m * (sim.impact_speed - float(ds.striker_velocity[-1])) + m * g * t
    assert abs(impulse / change - 1) < 0.01


def elastic_materials(tmp_path, bars_as_concrete=False):
    """Elastic concrete and steel (the bars' E and nu, or with ``bars_as_concrete`` the
    concrete's, so that the beam is a plain elastic prism), bonded elastically."""
    mats = load_yaml(ROOT / "resources" / "materials.yaml")["materials"]
    out = {"concrete": {"model": "elastic", "density": 2400.0, "youngs_modulus": 30.46e9, "poisson_ratio": 0.2}}
    for name, m in mats.items():
        if m["model"] == "steel":
            out[name] = dict(out["concrete"]) if bars_as_concrete else {k: m[k] for k in ("density", "youngs_modulus",
                                                                                          "poisson_ratio")}
    f = tmp_path / "elastic.yaml"
    # an elastic "concrete" has no strength for the fib bond law: bond the bars elastically
    f.write_text(yaml.safe_dump({"materials": out, "bond": {"law": "elastic"}}))
    return f


def test_quarter_and_full_models_agree(tmp_path):
    # acceptance: for an elastic beam struck from a low height (5 cm), the quarter and full
    # models agree on the peak mid-span deflection within 3 % (the same discrete problem:
    # the mirror images reproduce the missing parts), and so do their peak mid-span moments
    # (the quarter's cut doubled across the width plane, the full model's whole)
    peaks, moments = {}, {}
    for model in ("quarter", "full"):
        case = impact_case(model=model, drop_height=0.05, materials=str(elastic_materials(tmp_path)),
                           snapshots=[], time={"end": 0.008, "output_interval": 1e-4})
        sim = ImpactSimulation(case)
        sim.run(progress=False)
        ds = sim.to_dataset()
        peaks[model], moments[model] = float(ds.midspan_displacement.max()), float(ds.midspan_moment.max())
    assert peaks["quarter"] > 0 and moments["quarter"] > 0
    assert abs(peaks["quarter"] / peaks["full"] - 1) < 0.03
    assert abs(moments["quarter"] / moments["full"] - 1) < 0.03


def pressed_beam(tmp_path, surface, bars_as_concrete=False):
    """The elastic S1616 beam pressed slowly at mid-span (0.02 m/s to 0.5 mm, about five beam
    periods): the simulation, its dataset and its materials file."""
    v, end = 0.02, 0.025
    materials = elastic_materials(tmp_path, bars_as_concrete)
    case = impact_case(materials=str(materials), loading="displacement_control",
                       loading_velocity=v, gap=0.0, gravity=[0.0, 0.0, 0.0], snapshots=[], rate_effects=False,
                       time={"end": end, "output_interval": 2.5e-4}, solver={"contact_surface": surface})
    case.pop("drop_height")
    sim = ImpactSimulation(case)
    sim.run(progress=False)
    return sim, sim.to_dataset(), materials


def late_half(ds):
    return ds.time.values > float(ds.time[-1]) / 2


def pressed_beam_stiffness(sim, ds, materials):
    """Mid-span load over mid-height deflection (relative to the support) of a pressed beam,
    fitted over the second half, and the Timoshenko stiffness 1 / (L^3 / (48 E I) + L / (4 k G
    A)), k = 5/6, of the gross section and of the transformed one, I + sum (n - 1) A_s y^2
    over the longitudinal bars (perfect bond, the stirrups left out)."""
    late = late_half(ds)
    k = np.polyfit(ds.midspan_deflection_mid_height.values[late], ds.impact_force.values[late], 1)[0]
    L, b, h = sim.spec["span"], sim.spec["width"], sim.spec["depth"]
    mats = load_yaml(materials)["materials"]
    E, nu = mats["concrete"]["youngs_modulus"], mats["concrete"]["poisson_ratio"]
    bars = 0.0
    for n, layer in enumerate(sim.spec["longitudinal_bars"]):
        depth = layer["axis_depth"] if layer["face"] == "top" else h - layer["axis_depth"]
        ratio = mats[layer.get("material", layer.get("size"))]["youngs_modulus"] / E
        bars += (ratio - 1) * layer["count"] * bar_section(layer, f"longitudinal_bars.{n}")[2] * (depth - h / 2) ** 2

    def timoshenko(inertia):
        return 1 / (L ** 3 / (48 * E * inertia) + L / (4 * 5 / 6 * E / (2 * (1 + nu)) * b * h))

    return k, timoshenko(b * h ** 3 / 12), timoshenko(b * h ** 3 / 12 + bars)


ON_PRESSED_WORKER = pytest.mark.xdist_group("pressed_beam")


@pytest.fixture(scope="module")
def pressed_reinforced(tmp_path_factory):
    return pressed_beam(tmp_path_factory.mktemp("pressed"), "faces")


@pytest.mark.slow
def test_elastic_beam_on_rollers_has_the_simply_supported_stiffness(tmp_path):
    # reference: the Timoshenko stiffness of the simply supported plain beam (the bars given
    # the concrete's E, so the gross section is exact). Tolerance 5 %: the load spreads over the
    # striker's patch, the support sits on the discrete face and the fit averages the beam's
    # vibration. Measured -1.6 % (face contact, the default)
    k, k_gross, _ = pressed_beam_stiffness(*pressed_beam(tmp_path, "faces", bars_as_concrete=True))
    assert abs(k / k_gross - 1) < 0.05


@ON_PRESSED_WORKER
@pytest.mark.slow
def test_reinforced_elastic_beam_has_the_transformed_section_stiffness(pressed_reinforced):
    # reference: the Timoshenko stiffness of the transformed section (the four D16 bars with
    # n = E_s / E_c = 6.6 add 15 % to the gross section's). Tolerance 5 %, as above. Measured
    # -1.9 %. (It read -21 % while bars of an `elastic` material yielded at zero stress: see
    # test_reinforcement.py::test_a_bar_of_an_elastic_material_stays_elastic)
    k, _, k_transformed = pressed_beam_stiffness(*pressed_reinforced)
    assert abs(k / k_transformed - 1) < 0.05


@ON_PRESSED_WORKER
@pytest.mark.slow
def test_section_forces_balance_the_support_reactions(pressed_reinforced):
    # reference: statics of the free body between the quarter-span cut and the beam end,
    # inertia neglected (quasi-static, means over the second half): the cut's axial force
    # equals the rollers' horizontal forces, its shear force their vertical ones, and its
    # moment R (L/2 - x) plus the moment of their horizontal forces about the cut's centroid
    # (support and hold-down rollers touching the bottom and top faces at their crests).
    # Tolerances 1 % (forces) and 2 % (moment: the
    # rollers' contact patch has an uncertain lever); measured -0.3 %, -0.4 % and -1.2 %. The
    # horizontal force (2.2 kN, 7 % of the load) is the rollers' couple at the beam end.
    sim, ds, _ = pressed_reinforced
    late = late_half(ds)
    cut = dict(zip(ds.section.values, sim.recorder.cuts))["quarter_span"]
    zc = np.average(sim.particles.x[cut.layer, 2], weights=cut.area)
    end_forces = ds.wall_force.values[late] / 2  # whole beam: two ends
    N_ref = V_ref = M_ref = 0.0
    for k, body in enumerate(sim.rigid):
        if body.name.startswith(("support", "hold-down")):
            fx, fz = end_forces[:, k, 0].mean(), end_forces[:, k, 2].mean()
            z_touch = body.point[2] + (body.radius if body.name.startswith("support") else -body.radius)
            N_ref, V_ref = N_ref + fx, V_ref + fz
            M_ref += (body.point[0] - cut.x) * fz - (z_touch - zc) * fx
    forces = {name: float(ds[f"section_{name}"].sel(section="quarter_span")[late].mean())
              for name in ("axial_force", "shear_force", "bending_moment")}
    assert ds.section_x.sel(section="quarter_span") == pytest.approx(sim.spec["span"] / 4, abs=sim.case["spacing"])
    assert_allclose(forces["axial_force"], N_ref, rtol=0.01)
    assert_allclose(forces["shear_force"], V_ref, rtol=0.01)
    assert_allclose(forces["bending_moment"], M_ref, rtol=0.02)


@pytest.mark.slow
def test_particle_sphere_rollers_resist_the_end_rotation(tmp_path):
    # the particle-sphere contact's artefact, shown so that the docs' claim is checked: a roller
    # between two particle columns touches both (so does the hold-down roller), a couple one
    # spacing wide that resists the end rotation. The reinforced beam is more than 15 % stiffer
    # than the simply supported transformed section (measured +28.5 %); with face contact it is
    # 1.9 % softer (above)
    k, _, k_transformed = pressed_beam_stiffness(*pressed_beam(tmp_path, "particles"))
    assert k / k_transformed > 1.15


@pytest.mark.slow
def test_quasi_static_bending_first_yield_load():
    # acceptance: quasi-static three-point bending (displacement control at 0.1 m/s, about 20
    # beam periods to yield, dx = 25 mm, rates off): the load at which the bottom bars first
    # yield lies within 15 % of the section analysis, P_y = 4 M_y / L. The load is the striker
    # force averaged over the last millisecond before yield (a third of a beam period; the
    # contact force rings at particle scale, 1 % of P_y). Measured +10.7 % (+11.8 % at the yield
    # step itself). Before the hold-down roller kept its play (impact._place) the two rollers
    # squeezed the beam end as it slid: +15.4 %, the hold-down pressing with 1.5 P
    from sphrc.reinforcement import E_EQPS
    from sphrc.specimen import BAR_KIND

    v = 0.1
    case = impact_case(rate_effects=False, loading="displacement_control",
                       loading_velocity=v, gap=0.0, gravity=[0.0, 0.0, 0.0], snapshots=[],
                       time={"end": 0.016 / v, "output_interval": 1e-3})
    case.pop("drop_height")
    sim = ImpactSimulation(case)
    bottom = [k for k, b in enumerate(sim.model.bars) if b["kind"] == BAR_KIND and b["name"].startswith("bottom")]
    in_bottom_bars = np.isin(sim.members.elem_line, bottom)
    times, loads = [], []
    while sim.time < case["time"]["end"]:
        sim.step()
        times.append(sim.time)
        loads.append(-sim.factor * sim.wall_force[0][2])
        if sim.members.elem_state[in_bottom_bars, E_EQPS].max() > 0:
            break
    else:
        raise AssertionError("the bottom bars did not yield within 16 mm")
    times, loads = np.array(times), np.array(loads)
    load = loads[times > times[-1] - 1e-3].mean()
    p_y = 4 * sim.estimate["M_y"] / sim.spec["span"]
    assert abs(load / p_y - 1) < 0.15


@pytest.mark.parametrize("surface", ["particles", "faces"])
def test_rigid_bodies_rest_on_the_discrete_surface(surface):
    # the striker starts exactly `gap` above the nearest contact points and the support
    # roller touches them: particle spheres of radius dx/2 (they sit half a spacing off the
    # symmetry lines, so the continuum geometry would leave 12.5 mm and 2 mm gaps at dx =
    # 25 mm) or the face points (radius 0, an eighth of a spacing off those lines). On face
    # points the hold-down roller keeps 2 g from them, g = R - sqrt(R^2 - a^2) the height of
    # the support's crest over its nearest points a off its line (0.2 mm): a point riding over
    # that crest then just reaches the hold-down's (impact._place). Tolerance round-off
    sim = ImpactSimulation(impact_case(gap=0.002, solver={"contact_surface": surface}))
    X, rp = sim.assembly.contact.X, sim.assembly.contact.radius
    striker, support, hold_down = sim.rigid[0], sim.rigid[1], sim.rigid[2]
    assert np.linalg.norm(X - striker.center, axis=1).min() - (striker.radius + rp) == pytest.approx(0.002, abs=1e-12)
    gaps = []
    for roller in (support, hold_down):
        d = X - roller.point
        d[:, 1] = 0.0  # the roller's axis is along y
        gaps.append(np.linalg.norm(d, axis=1).min() - (roller.radius + rp))
    R, a = support.radius + rp, np.abs(X[:, 0] - support.point[0]).min()
    g = R - np.sqrt(R ** 2 - a ** 2)
    assert gaps[0] == pytest.approx(0.0, abs=1e-12)
    assert gaps[1] == pytest.approx(0.0 if surface == "particles" else 2 * g, abs=1e-12)
    if surface == "faces":
        assert 0.9 * sim.case["spacing"] / 8 < a <= sim.case["spacing"] / 8 + 1e-12
        # the crest about g above the face plane (5 %: the top face's points are not placed exactly like
        # the bottom's; measured +1.6 %)
        assert hold_down.point[2] - hold_down.radius - sim.spec["depth"] == pytest.approx(g, rel=0.05)
