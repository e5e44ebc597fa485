"""A reinforced concrete prism pulled by its bar: cracking, tension stiffening, yield.

A 0.4 m prism of 100 x 100 mm (f'c = 30 MPa, f_t = 1.81 MPa, E_c = 25.7 GPa) around one
10 mm bar (f_y = 500 MPa, no hardening), fib MC2010 bond, pulled at both bar ends
(0.1 m/s in all: the elastic wave crosses the prism about 30 times before it cracks; at
0.05 m/s the plateau force differed by less than 1 %, measured once). The member force is the
reaction at the bar ends. References, each from the section alone:

* first cracking at N_cr = f_t (A_c + n A_s), A_c net, n = E_s / E_c;
* tension stiffening: after cracking, the mean strain of the bar is below the bare bar's
  N / (E_s A_s) by beta f_t (1 + n rho) / (rho E_s) (EN 1992-1-1 eq. 7.9 and fib Model Code
  2010, with beta = k_t = 0.6 short-term, 0.4 long-term; they subtract the concrete's mean
  strain too, which is below 0.03 of that term here);
* yield of the member at A_s f_y: at an open crack the bar alone carries the member force.
"""

import copy

import numpy as np
import pytest
from numpy.testing import assert_allclose

from sphrc.config import check_material
from sphrc.reinforcement import E_EQPS
from sphrc.simulation import Simulation
from sphrc.state import S_DAMAGE

# all tests on one xdist worker, so that each variant's pull runs once
pytestmark = [pytest.mark.slow, pytest.mark.xdist_group("reinforced_prism")]  # about 30-60 s

L, B, D, DX = 0.4, 0.1, 0.010, 0.02
STEEL = {"model": "steel", "density": 7850.0, "youngs_modulus": 2.0e11, "poisson_ratio": 0.3,
         "yield_strength": 500e6, "hardening_modulus": 0.0, "fracture_strain": 0.2,
         "rate_effects": {"yield": False}}
CONCRETE = {"model": "concrete", "compressive_strength": 30e6,
            "rate_effects": {"compression": False, "tension": False}}


def pulled_reinforced_prism(speed=0.1, elongation=2.0e-3, every=20, solver=None):
    """History rows (elongation between the bar ends, member force, fully cracked particles,
    largest bar plastic strain, damaged particles) and the finished simulation."""
    case = {"geometry": {"lower": [0, 0, 0], "upper": [L, B, B], "spacing": DX},
            "material": copy.deepcopy(CONCRETE),
            "reinforcement": [{"start": [0.0, B / 2, B / 2], "end": [L, B / 2, B / 2], "diameter": D,
                               "material": copy.deepcopy(STEEL)}],
            "bond": {"law": "fib2010"}, "solver": dict(solver or {}),
            "time": {"end": 1.0, "output_interval": 1.0}}
    sim = Simulation(case)
    p, m = sim.particles, sim.members
    a, b = m.node[0], m.node[-1]
    for k, sign in ((a, -1.0), (b, 1.0)):
        p.bc_mask[k] = True
        p.bc_velocity[k] = [0.5 * sign * speed, 0.0, 0.0]
        p.v[k] = p.bc_velocity[k]
    rows = []
    while p.u[b, 0] - p.u[a, 0] < elongation:
        sim.step()
        if sim.step_count % every == 0:
            # reactions at the held nodes: minus the bar and bond forces acting on them
            force = 0.5 * (p.f_rebar[a, 0] - p.f_rebar[b, 0])
            damage = p.state[:, S_DAMAGE:S_DAMAGE + 3].max(axis=1)
            rows.append((p.u[b, 0] - p.u[a, 0], force, int((damage > 0.99).sum()),
                         m.elem_state[:, E_EQPS].max(), int((damage > 0.0).sum())))
    return np.array(rows), sim


VARIANTS = {"default": {}, "no damage floor": {"hourglass_damage_floor": 0.0}}


@pytest.fixture(scope="module", params=list(VARIANTS))
def prism(request):
    """The pull with the default solver, and with the hourglass control released fully in
    damaged concrete (hourglass_damage_floor 0, as in the plain-prism test)."""
    return pulled_reinforced_prism(solver=VARIANTS[request.param]) + (request.param,)


def section(sim):
    concrete = check_material(copy.deepcopy(CONCRETE))
    As = np.pi * D ** 2 / 4
    Ac = B * B - As  # net concrete area
    n = STEEL["youngs_modulus"] / concrete["youngs_modulus"]
    return concrete["tensile_strength"], As, Ac, n


def expected_failure(check, reason):
    """A shortfall recorded strictly: ``check`` must fail (else this test fails, so that a fix
    is noticed), then the test is marked as an expected failure with ``reason``."""
    with pytest.raises(AssertionError):
        check()
    pytest.xfail(reason)


def test_cracking_starts_at_the_section_cracking_force(prism):
    # reference N_cr = f_t (A_c + n A_s) = 19.0 kN: damage starts within 10 % of it (the force
    # is sampled every 20 steps; measured -3.6 % with both variants)
    rows, sim, _ = prism
    ft, As, Ac, n = section(sim)
    onset = np.argmax(rows[:, 4] > 0)
    assert 0 < onset <= np.argmax(rows[:, 2] > 0)
    assert_allclose(rows[onset, 1], ft * (Ac + n * As), rtol=0.10)


def test_force_peaks_at_the_section_cracking_force(prism):
    # the "cracking load" a test reads: the force peak before the first fully open crack, at
    # N_cr within 10 %. Not met: +27 % (default) and +21 % (no floor). The first particle to
    # crack lies next to the bar, where the bond concentrates the concrete strain (at 0.75 N_cr
    # the bar strain at mid-length is about twice the concrete's), so the force still rises
    # while the crack crosses the section
    rows, sim, _ = prism
    ft, As, Ac, n = section(sim)
    first = np.argmax(rows[:, 2] > 0)
    assert first > 0

    def check():
        assert_allclose(rows[:first + 1, 1].max(), ft * (Ac + n * As), rtol=0.10)
    expected_failure(check, "the force peaks 21-27 % above N_cr while the first crack crosses the section")


def test_cracked_member_is_stiffer_than_its_bare_bar(prism):
    # tension stiffening between cracking and yield: beta (module docstring) from the mean
    # strain between the bar ends at member forces of 25-35 kN (0.64-0.89 A_s f_y), within the
    # codes' 0.4 (long-term) to 0.6 (short-term). Measured 0.47-0.53 with the default solver;
    # without the hourglass damage floor 0.35-0.47, below the range at the low forces (the
    # floor's bridging of open cracks adds stiffening, see the yield test)
    rows, sim, variant = prism
    ft, As, Ac, n = section(sim)
    Es, rho = STEEL["youngs_modulus"], As / Ac
    after = rows[np.argmax(rows[:, 2] > 0):]
    sel = (after[:, 1] > 25e3) & (after[:, 1] < 35e3)
    assert sel.sum() >= 5
    bare = after[sel, 1] / (Es * As)
    mean = after[sel, 0] / L
    beta = (bare - mean) / (ft * (1 + n * rho) / (rho * Es))
    assert beta.min() > 0.0  # the concrete between the cracks carries tension

    def check():
        assert 0.4 <= beta.min() and beta.max() <= 0.6, (beta.min(), beta.max())
    if variant == "no damage floor":
        expected_failure(check, "without the damage floor beta is 0.35-0.47, below 0.4 over part of the range")
    check()


def member_yields_at_the_bar_yield_force(rows):
    # acceptance: the force plateau (elongation 1.5-2 mm, 1.5-2 times the bare bar's yield
    # elongation of 1 mm) equals A_s f_y = 39.3 kN within 5 %, with the bar plastic
    As = np.pi * D ** 2 / 4
    plateau = rows[rows[:, 0] > 1.5e-3, 1]
    assert plateau.size >= 5
    assert rows[-1, 3] > 1e-3  # largest equivalent plastic strain of a bar element
    assert_allclose(plateau, As * STEEL["yield_strength"], rtol=0.05)


def test_member_yields_at_the_bar_yield_force(prism):
    rows, _, variant = prism
    if variant == "default":
        # the default hourglass damage floor (0.25) bridges open cracks (0.24 f_t in the plain
        # prism): the plateau lies 2.5 % below to 7.2 % above A_s f_y, and six layers crack
        # instead of one crack band of two
        expected_failure(lambda: member_yields_at_the_bar_yield_force(rows),
                         "the default hourglass damage floor bridges open cracks (plateau up to +7.2 % of A_s f_y)")
    member_yields_at_the_bar_yield_force(rows)  # measured -0.7 % to +1.4 %


def test_numerical_devices_take_little_of_the_work(prism):
    # the brief's criterion: viscosity and hourglass control each at most 5 % of the work of
    # the pull (trapezoidal sum of force x elongation). Measured: AV 0.3 / 0.1 %, hourglass
    # 2.1 / 0.1 % (default / no floor); the bond law dissipates 5-6 % (physical slip)
    rows, sim, _ = prism
    work = np.trapezoid(rows[:, 1], rows[:, 0])
    assert work > 0.0
    for key in ("viscous_work", "hourglass_work"):
        assert abs(sim.work[key]) < 0.05 * work, (key, sim.work[key], work)
