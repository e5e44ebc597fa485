"""Elastic bar striking a rigid wall (model-assumptions §7)."""

import numpy as np
import pytest

from references import STEEL
from sphrc.simulation import Simulation


def run_bar(dx):
    L, v0 = 0.1, 5.0
    c0 = np.sqrt(STEEL["youngs_modulus"] / STEEL["density"])
    case = {
        "geometry": {"lower": [0, 0, 0], "upper": [0.01, 0.01, L], "spacing": dx},
        "material": STEEL,
        "initial_velocity": [0, 0, -v0],
        "walls": [{"name": "floor", "point": [0, 0, 0], "normal": [0, 0, 1]}],
        "solver": {"artificial_viscosity": {"alpha": 0.0, "beta": 0.0}},
        "time": {"end": 3 * L / c0, "output_interval": 2e-7},
    }
    sim = Simulation(case)
    ds = sim.run(progress=False).to_dataset()
    return sim, ds, L, c0, v0


@pytest.fixture(scope="module")
def bar_on_wall():
    return run_bar(2.5e-3)


def rebound_ratio(sim, v0):
    p = sim.particles
    return (p.mass * p.v[:, 2]).sum() / p.mass.sum() / v0


def test_contact_time_is_two_transits(bar_on_wall):
    # reference: 1-D wave theory, contact lasts 2 L / c0. Tolerance 5 %: the penalty layer
    # and the particle radius add a fraction of dx / L = 2.5 %.
    sim, ds, L, c0, v0 = bar_on_wall
    F = ds.wall_force.sel(wall="floor", component="z").values
    t = ds.time.values[F > 0]
    assert abs((t.max() - t.min()) / (2 * L / c0) - 1) < 0.05


def test_rebound_speed_approaches_impact_speed(bar_on_wall):
    # reference: a free elastic bar leaves a rigid wall with its impact speed (1-D theory).
    # The discrete bar keeps part of the energy in high-frequency ringing of the steep wave
    # front; that loss is first order in dx (measured: 5.6 % at dx = L/20, 3.6 % at L/40).
    # Tolerance 5 % at dx = L/40, and the error must fall with refinement.
    sim, ds, L, c0, v0 = bar_on_wall
    fine = abs(rebound_ratio(sim, v0) - 1)
    coarse_sim, *_ = run_bar(5e-3)
    coarse = abs(rebound_ratio(coarse_sim, v0) - 1)
    assert fine < 0.05
    assert fine < 0.8 * coarse


def test_impulse_equals_momentum_change(bar_on_wall):
    # reference: Newton's second law for the whole bar: the time integral of the contact force
    # equals the momentum change, since the internal SPH forces cancel in pairs. Tolerance 1 %.
    sim, ds, L, c0, v0 = bar_on_wall
    p = sim.particles
    momentum_change = (p.mass * p.v[:, 2]).sum() - p.mass.sum() * (-v0)
    impulse = float(ds.wall_impulse.sel(wall="floor", component="z")[-1])
    assert abs(impulse / momentum_change - 1) < 0.01


def test_support_friction_follows_regularised_coulomb():
    # reference: the documented law of a support roller, normal f_n = kappa E dx d and
    # tangential |f_t| = mu f_n tanh(|v_t| / v_slip) against the sliding velocity (1e-12)
    from sphrc.contact import RigidCylinder
    from sphrc.particles import Particles

    dx, E, mu, v_slip = 0.01, 3e10, 0.4, 1e-3
    p = Particles(np.array([[0.0, 0.0, 0.004]]), np.array([dx ** 3]), np.array([2400.0]),
                  np.zeros(1, dtype=np.int32), dx)
    p.x[:] = p.X
    p.v[:] = [0.002, 0.0, -0.1]  # sliding along x at 2 mm/s, approaching along z
    roller = RigidCylinder("support", [0.0, 0.0, -0.025], [0, 1, 0], 0.025, friction=mu, slip_velocity=v_slip)
    force = roller.contact(p.x, p.v, np.array([E * dx]), dx / 2, p.f_contact)
    penetration = 0.025 + dx / 2 - (0.004 + 0.025)
    fn = E * dx * penetration
    np.testing.assert_allclose(force, [-mu * fn * np.tanh(0.002 / v_slip), 0.0, fn], rtol=1e-12)
    np.testing.assert_allclose(p.f_contact[0], force, rtol=1e-12)
