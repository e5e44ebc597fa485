"""Quarter model with two symmetry planes against the full model (model-assumptions §2)."""

import pytest
import numpy as np

from conftest import beam_case, excite_first_mode, relative_midspan_deflection
from references import STEEL, timoshenko_free_free_frequency
from sphrc.simulation import Simulation

pytestmark = pytest.mark.slow  # quarter and full model runs


def test_quarter_model_matches_full_model():
    # reference: the full model of the same elastic free-free beam vibrating in its first
    # (symmetric) mode; the quarter model has mirror planes at mid-span (x) and mid-width (y).
    # Tolerance 2 % of the peak deflection (acceptance); both are the same discrete problem,
    # so they should agree to round-off.
    d, ratio = 0.02, 10
    T = 1 / timoshenko_free_free_frequency(STEEL["youngs_modulus"], STEEL["poisson_ratio"],
                                           STEEL["density"], d, d, ratio * d)
    out = {}
    for sym in (False, True):
        case, L, speed = beam_case(4, ratio, d, end_periods=1.0, period=T, symmetric=sym)
        sim = Simulation(case)
        excite_first_mode(sim, L, speed)
        ds = sim.run(progress=False).to_dataset()
        out[sym] = (ds.time.values, relative_midspan_deflection(ds), sim.particles.n)
    (t_full, w_full, n_full), (t_q, w_q, n_q) = out[False], out[True]
    assert n_q * 4 == n_full
    w_q_on_full = np.interp(t_full, t_q, w_q)
    assert np.abs(w_q_on_full - w_full).max() < 0.02 * np.abs(w_full).max()
