"""A plain concrete prism pulled apart: one crack, its fracture energy and its opening.

Reference: the fracture energy G_f of the material (crack-band regularisation, Bazant & Oh
1983) and a stress-free crack once it has opened past w_u = 2 G_f / f_t. The prism is held at
one end and pulled slowly at the other (v = 0.02 m/s, a quasi-static load: the elastic wave
crosses it 400 times before it cracks); no viscosity.
"""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from sphrc.simulation import Simulation
from sphrc.state import S_DAMAGE, S_WD

pytestmark = pytest.mark.slow  # notched-prism fracture runs at two spacings


def pulled_prism(dx, length=0.21, width=0.04, speed=0.02, elongation=3e-4, floor=0.0, frame="fixed",
                 form="ganzenmueller"):
    case = {"geometry": {"lower": [0, 0, 0], "upper": [length, width, width], "spacing": dx},
            "material": {"model": "concrete", "compressive_strength": 42e6, "crack_frame": frame,
                         "rate_effects": {"compression": False, "tension": False}},
            "fixed": [{"lower": [0, 0, 0], "upper": [dx, width, width], "velocity": [0.0, None, None]},
                      {"lower": [length - dx, 0, 0], "upper": [length, width, width],
                       "velocity": [speed, None, None]}],
            "solver": {"artificial_viscosity": {"alpha": 0.0, "beta": 0.0}, "hourglass_damage_floor": floor,
                       "hourglass_form": form},
            "time": {"end": 1.0, "output_interval": 1.0}}
    sim = Simulation(case)
    p = sim.particles
    right = p.bc_mask[:, 0] & (p.bc_velocity[:, 0] > 0)
    peak = 0.0
    while p.u[right, 0].mean() < elongation:
        sim.step()
        peak = max(peak, p.stress[~p.bc_mask[:, 0], 0, 0].max())
    return sim, peak


@pytest.mark.parametrize("dx,width,frame,form", [(0.015, 0.045, "fixed", "ganzenmueller"),
                                                  (0.01, 0.04, "fixed", "ganzenmueller"),
                                                  (0.01, 0.04, "rotating", "ganzenmueller"),
                                                  (0.01, 0.04, "fixed", "variational")])
def test_one_crack_dissipates_the_fracture_energy_and_then_carries_nothing(dx, width, frame, form):
    # acceptance: dissipation per crack = G_f within 10 % at two spacings (measured 1.03 and
    # 1.02 at 15 and 10 mm with the default crack band of 2 dx: the crack localises in one
    # layer next to the held end, which the nodal integration spreads over about two); after
    # opening, the cracked particles carry < 1 % of f_t across the crack (measured 2e-4); the
    # largest particle stress reaches f_t (5 %; measured +3.5 % at 10 mm, the overshoot of the
    # step in which the crack starts). The mean stress F/A peaks lower (0.91-0.93 f_t):
    # the crack starts at the stress concentration next to the held end layer. The hourglass
    # damage floor is off here: at its default 0.25 it bridges the open crack (0.24 f_t left
    # at 10 mm), see docs/method.md. The rotating crack frame (crack_frame: rotating) must do
    # the same: in a prism pulled along its axis the principal directions stay put. So must
    # the variational hourglass form (solver.hourglass_form; measured 1.03 G_f, 2e-4 f_t).
    sim, peak = pulled_prism(dx, width=width, frame=frame, form=form)
    p, mat = sim.particles, sim.case["material"]
    ft, gf = mat["tensile_strength"], mat["fracture_energy"]
    assert_allclose(peak, ft, rtol=0.05)
    damage = p.state[:, S_DAMAGE:S_DAMAGE + 3]
    cracked = damage[:, 0] > 0.99
    assert cracked.any()
    dissipated = float(p.state[:, S_WD] @ p.vol)
    assert_allclose(dissipated / (gf * width * width), 1.0, rtol=0.10)
    assert abs(p.stress[cracked, 0, 0]).max() < 0.01 * ft
    # one crack: the fully cracked particles lie within 3 layers
    layers = np.unique(np.round(p.X[cracked, 0] / dx))
    assert np.ptp(layers) <= 2
    # the crack opening h d kappa (the figures' crack width): once the crack carries no stress,
    # the prism's whole elongation is the opening of its one crack. Largest within 5 % (measured
    # -1.6 / -1.9 %), the mean over the fully cracked particles within 20 % (measured -15 %: the
    # particles at the prism's faces open less); the open-crack share is their volume share
    opening = sim.recorder.crack_opening()[:, 0]
    elongation = 3e-4
    assert_allclose(opening.max(), elongation, rtol=0.05)
    assert_allclose(opening[cracked].mean(), elongation, rtol=0.20)
    assert sim.recorder.open_crack_fraction() == pytest.approx(float(p.vol[cracked].sum() / p.vol.sum()))
