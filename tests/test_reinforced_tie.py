"""A reinforced tie with many cracks: crack spacing and tension stiffening against resolution.

The tension chord of S1616: 150 x 75 mm of the default concrete (f'c = 42 MPa, f_t = 2.14 MPa,
E_c = 30.5 GPa, G_f = 120 N/m, rates off) around two D16 bars (f_y = 426 MPa), fib MC2010 bond,
0.6 m long; a quarter by symmetry (mid-length and mid-width: one bar, 75 x 75 mm, 0.3 m), the
bar pulled at its free end at 0.1 m/s until the member carries 0.95 A_s f_y. The ends are free,
so the load enters the concrete through the bond and cracks form one after another.

References:

* stabilised cracking: a crack forms where the bond has built the concrete stress up to f_t
  again, one transfer length l_t = f_t A_c / (tau_bm pi d) from the last, so the spacing lies
  in l_t to 2 l_t (60-120 mm with tau_bm = 1.8 f_t, fib Model Code 2010 7.6.4, short-term;
  MC2010's design value adds an empirical cover term, k c = 29.5 mm, and gives 89-179 mm);
* tension stiffening: the elongation is below the bare bar's N L / (E_s A_s) by
  beta f_t (1 + n rho) / (rho E_s) L with beta = 0.4-0.6 (EN 1992-1-1 7.3.4, MC2010), for a
  long member; a short one is stiffer by its uncracked ends.

What is checked is convergence, the brief's criterion: the crack pattern and the member's
elongation at a given force must agree at 12.5 and 9.375 mm. The four-spacing study of the
0.6 m half tie (docs/results.md, `docs/scripts/tie_ladder.py`) showed 100 / 94 / 70 / 66 mm spacings at 25 / 18.75 / 12.5 /
9.375 mm: the coarse spacings cannot resolve a transfer length of 60 mm.
"""

import numpy as np
import pytest

from sphrc.simulation import Simulation

# both tests on one xdist worker, so that the module fixture runs once
pytestmark = [pytest.mark.slow, pytest.mark.xdist_group("reinforced_tie")]  # about a minute

HALF_LENGTH, SIDE, D = 0.3, 0.075, 0.016
AS = np.pi * D ** 2 / 4
FY, ES = 426e6, 2.0e11
STEEL = {"model": "steel", "density": 7850.0, "youngs_modulus": ES, "poisson_ratio": 0.3,
         "yield_strength": FY, "hardening_modulus": 2.0e9, "fracture_strain": 0.1,
         "rate_effects": {"yield": False}}
CONCRETE = {"model": "concrete", "compressive_strength": 42e6, "fracture_energy": 120.0,
            "rate_effects": {"compression": False, "tension": False}}


def pulled_tie(dx, half_length=HALF_LENGTH, speed=0.1, every=20):
    """(elongation, force) rows of the pull, the crack positions along the tie at the end (the
    local maxima, above a quarter of the largest, of the mean crack opening of each layer of
    particles across the tie), the layers' positions and mean openings, and the simulation."""
    case = {"geometry": {"lower": [0, 0, 0], "upper": [half_length, SIDE, SIDE], "spacing": dx},
            "material": dict(CONCRETE), "symmetry": {"x": 0.0, "y": 0.0},
            "reinforcement": [{"start": [0.0, SIDE / 2, SIDE / 2], "end": [half_length, SIDE / 2, SIDE / 2],
                               "diameter": D, "material": dict(STEEL)}],
            "bond": {"law": "fib2010"}, "time": {"end": 1.0, "output_interval": 1.0}}
    sim = Simulation(case)
    p, m = sim.particles, sim.members
    end = m.node[np.argmax(p.X[m.node, 0])]
    p.bc_mask[end] = True
    p.bc_velocity[end] = [speed, 0.0, 0.0]
    p.v[end] = p.bc_velocity[end]
    rows = [(0.0, 0.0)]
    while rows[-1][1] < 0.95 * AS * FY:
        sim.step()
        if sim.step_count % every == 0:
            rows.append((p.u[end, 0], -p.f_rebar[end, 0]))
    concrete = sim.assembly.active  # the SPH particles, not the bar nodes
    opening = sim.recorder.crack_opening().max(axis=1)
    layers = np.unique(np.round(p.X[concrete, 0], 9))
    w = np.array([opening[concrete & np.isclose(p.X[:, 0], x)].mean() for x in layers])
    peak = (w > 0.25 * w.max()) & (w >= np.r_[0.0, w[:-1]]) & (w > np.r_[w[1:], 0.0])
    return np.array(rows), layers[peak], (layers, w), sim


@pytest.fixture(scope="module")
def ties():
    return {dx: pulled_tie(dx) for dx in (0.0125, 0.009375)}


def test_the_crack_pattern_converges(ties):
    # the same number of cracks at both spacings and mean spacings within 10 % (measured: 4
    # cracks, 62.5 and 59.4 mm, one of them on the mid-length plane). They lie at the low end
    # of the bond theory's l_t to 2 l_t (60-120 mm) and below MC2010's 89-179 mm
    (_, a, _, _), (_, b, _, _) = ties[0.0125], ties[0.009375]
    assert a.size >= 3 and a.size == b.size, (a, b)
    sa, sb = np.diff(a).mean(), np.diff(b).mean()
    assert abs(sb / sa - 1) < 0.10, (sa, sb)


def test_the_member_stiffness_converges(ties):
    # the elongation at 0.3, 0.6 and 0.9 A_s f_y agrees within 5 % at the two spacings
    # (measured within 1 %), and is below the bare bar's at each: the concrete between the
    # cracks carries tension (measured beta = 0.50-0.71, the short tie's ends uncracked;
    # viscosity 0.1 % and hourglass control 1.3 % of the work of the pull)
    levels = np.array([0.3, 0.6, 0.9]) * AS * FY
    elong = {}
    for dx, (rows, *_) in ties.items():
        rising = np.maximum.accumulate(rows[:, 1])  # the force rings by about 1 kN at cracking
        elong[dx] = np.array([rows[np.argmax(rising >= f), 0] for f in levels])
        assert np.all(elong[dx] < levels * HALF_LENGTH / (ES * AS)), (dx, elong[dx])
    np.testing.assert_allclose(elong[0.009375], elong[0.0125], rtol=0.05)
