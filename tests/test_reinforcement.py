"""Reinforcement as 1-D truss members bonded to the concrete (reinforcement.py, bond.py).

References: the configured bond law itself (pull-out), the elastic bar (axial wave speed
sqrt(E / rho)), A_s f_y (yield of an embedded bar) and momentum conservation of the bond.
"""

import copy

import numpy as np
import pytest
from numpy.testing import assert_allclose

from sphrc.bond import bond_envelope
from sphrc.config import ConfigError, check_material
from sphrc.reinforcement import E_EQPS, E_FAILED
from sphrc.simulation import Simulation

D = 0.016
STEEL = {"model": "steel", "density": 7850.0, "youngs_modulus": 2.0e11, "poisson_ratio": 0.3,
         "yield_strength": 500e6, "hardening_modulus": 0.0, "fracture_strain": 0.2,
         "rate_effects": {"yield": False}}
CONCRETE = {"model": "concrete", "compressive_strength": 30e6,
            "rate_effects": {"compression": False, "tension": False}}


def pull_out_case(bond=None, length=0.06, dx=0.01):
    """A bar of diameter 16 mm along x through a concrete block held fixed."""
    return {"geometry": {"lower": [0, 0, 0], "upper": [length, 0.04, 0.04], "spacing": dx},
            "material": copy.deepcopy(CONCRETE),
            "reinforcement": [{"start": [0.0, 0.02, 0.02], "end": [length, 0.02, 0.02], "diameter": D,
                               "material": copy.deepcopy(STEEL)}],
            "bond": bond or {}, "fixed": [{"lower": [0, 0, 0], "upper": [length, 0.04, 0.04]}],
            "time": {"end": 1.0, "output_interval": 1.0}}


def pull(sim, speed, slip_end, samples=30):
    """Pull the last bar node along x at ``speed``; returns (loaded-end slip, pull force,
    bond force from the law at every node's own slip)."""
    p, m = sim.particles, sim.members
    nodes = m.node
    p.bc_mask[nodes] = False
    last = nodes[-1]
    p.bc_mask[last] = True
    p.bc_velocity[last] = [speed, 0.0, 0.0]
    p.v[last] = p.bc_velocity[last]
    every = max(int(slip_end / speed / 6e-7 / samples), 1)
    out = []
    while p.u[last, 0] < slip_end:
        sim.step()
        if sim.step_count % every == 0:
            out.append((p.u[last, 0], -p.f_rebar[last, 0], m.bond_state[:, 1] @ m.perimeter_length))
    return np.array(out)


@pytest.mark.parametrize("law", ["fib2010", "elastic"])
def test_pull_out_force_follows_the_bond_law(law):
    # reference: F = tau(s) pi d L_b for the configured law at the loaded-end slip, within 5 %
    # (acceptance) for slips of 0.3-3 mm (fib2010) or 0.2-0.5 mm (elastic); the bar's own
    # elongation makes the slip vary by ~2 % along the bonded length
    # the elastic bond softer than the bar (stiffness 0.01), so that the slip is uniform
    bond = {"law": law} if law == "fib2010" else {"law": law, "stiffness": 0.01}
    sim = Simulation(pull_out_case(bond))
    s_end, speed = (3e-3, 0.1) if law == "fib2010" else (0.5e-3, 0.02)  # the soft bond rings more
    res = pull(sim, speed, s_end)
    s, F, F_nodes = res.T
    concrete = check_material(copy.deepcopy(CONCRETE))
    tau = bond_envelope(s, sim.case["bond"], concrete, D)
    L_b = sim.members.perimeter_length.sum() / (np.pi * D)
    assert_allclose(L_b, 0.06, rtol=1e-12)
    sel = s > (0.3e-3 if law == "fib2010" else 0.2e-3)
    assert_allclose(F[sel], tau[sel] * np.pi * D * L_b, rtol=0.05)
    # nearly quasi-static: the pull equals the sum of the nodal bond forces within 3 % (the
    # bar rings axially at this pull rate: measured 1.9 %)
    assert_allclose(F[sel], F_nodes[sel], rtol=0.03)


def test_bond_forces_conserve_momentum():
    # the reaction goes to the concrete with the interpolation weights: total force zero to
    # round-off; the weights reproduce a constant and a linear field exactly (1e-12)
    sim = Simulation(pull_out_case({"law": "elastic"}))
    p, m = sim.particles, sim.members
    rng = np.random.default_rng(1)
    p.u[:] = 1e-5 * rng.standard_normal(p.u.shape)
    sim._compute_forces()
    assert abs(p.f_rebar.sum(axis=0)).max() < 1e-9 * abs(p.f_rebar).max()
    for n in range(m.node.size):
        k = slice(m.bond_offsets[n], m.bond_offsets[n + 1])
        phi, X = m.bond_phi[k], p.X[m.bond_j[k]]
        assert_allclose(phi.sum(), 1.0, rtol=1e-12)
        assert_allclose(phi @ X, p.X[m.node[n]], atol=1e-12)


def test_an_embedded_bar_yields_at_its_yield_force():
    # reference: a 0.3 m bar whose bond capacity (tau_max pi d L = 206 kN) exceeds its yield
    # force A_s f_y = 100.5 kN: the loaded element's force levels at A_s f_y (1 %, no
    # hardening) and it is plastic
    case = pull_out_case({"law": "fib2010"}, length=0.3, dx=0.02)
    sim = Simulation(case)
    res = pull(sim, 0.5, 4e-3)
    A = np.pi * D ** 2 / 4
    # the pull is the last element's force plus the last node's own bond force
    assert_allclose(sim.members.axial_force()[-1], A * STEEL["yield_strength"], rtol=0.01)
    assert res[-1, 1] > A * STEEL["yield_strength"]
    assert sim.members.elem_state[-1, 1] > 0.0  # equivalent plastic strain of the last element


def test_a_bar_of_an_elastic_material_stays_elastic():
    # reference: Hooke's law N = E A eps at the loaded element, 1e-9 (the same arithmetic).
    # Regression: an `elastic` bar material has no yield strength in the table, and the truss
    # update took it as f_y = 0: such bars yielded at zero stress and broke (eps_f = 0) at the
    # first step, so the elastic verification beams had bars that carried nothing
    case = pull_out_case({"law": "fib2010"}, length=0.3, dx=0.02)
    case["reinforcement"][0]["material"] = {k: STEEL[k] for k in ("density", "youngs_modulus", "poisson_ratio")}
    case["reinforcement"][0]["material"]["model"] = "elastic"
    sim = Simulation(case)
    pull(sim, 0.5, 4e-3)
    m = sim.members
    A = np.pi * D ** 2 / 4
    assert m.axial_strain()[-1] > 1.5 * STEEL["yield_strength"] / STEEL["youngs_modulus"]  # past steel's yield
    assert_allclose(m.axial_force()[-1], STEEL["youngs_modulus"] * A * m.axial_strain()[-1], rtol=1e-9)
    assert not m.elem_state[:, E_EQPS].any() and not m.elem_state[:, E_FAILED].any()


def test_a_bar_outside_the_concrete_is_refused():
    case = pull_out_case()
    case["reinforcement"][0].update(start=[0.0, 0.5, 0.5], end=[0.06, 0.5, 0.5])
    with pytest.raises(ValueError, match="too few to interpolate"):
        Simulation(case)


def test_a_bar_ending_on_a_symmetry_plane_goes_on_as_its_image():
    # a half model's bar that starts on the symmetry plane x = 0 is joined to its mirror image
    # by one element (reference length: twice the first node's distance, ds). Reference: a
    # uniform axial strain eps is in equilibrium, so the truss force on every node but the
    # free end is zero (round-off), and the element across the plane carries E A eps like the
    # others. Without the image the node beside the plane had E A eps unbalanced and the bar
    # slid through the concrete.
    case = pull_out_case({"law": "elastic"}, length=0.1)
    case["symmetry"] = {"x": 0.0}
    sim = Simulation(case)
    p, m = sim.particles, sim.members
    first = m.node[np.argmin(p.X[m.node, 0])]
    across = np.flatnonzero(m.elem_mirror)
    assert across.size == 1 and m.elem_a[across[0]] == first and m.elem_mirror[across[0]] == 1
    assert_allclose(m.elem_length[across[0]], 2 * p.X[first, 0], rtol=1e-12)
    eps = 1e-4
    p.x[:] = p.X * [1.0 + eps, 1.0, 1.0]
    p.u[:] = p.x - p.X
    sim._compute_forces(dt=1e-9)  # dt > 0: the element stresses are updated
    A = np.pi * D ** 2 / 4
    assert_allclose(m.axial_force(), STEEL["youngs_modulus"] * A * eps, rtol=1e-9)
    last = m.node[np.argmax(p.X[m.node, 0])]
    interior = np.setdiff1d(m.node, [last])
    assert abs(p.f_rebar[interior, 0]).max() < 1e-9 * STEEL["youngs_modulus"] * A * eps


def test_a_bar_ending_obliquely_on_a_symmetry_plane_is_refused():
    case = pull_out_case()
    case["symmetry"] = {"x": 0.0}
    case["reinforcement"][0].update(start=[0.0, 0.01, 0.02], end=[0.06, 0.03, 0.02])
    with pytest.raises(ConfigError, match="reinforcement.0.start"):
        Simulation(case)
