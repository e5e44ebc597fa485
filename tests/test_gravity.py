"""Free fall under gravity."""

import numpy as np
from numpy.testing import assert_allclose

from references import STEEL
from sphrc.simulation import Simulation


def test_free_fall():
    # reference: a free body falls rigidly, u_z = -g t^2 / 2, and gravity's work equals the
    # kinetic energy gained. Velocity Verlet is exact for constant acceleration, so the
    # tolerance is round-off (1e-9 relative); stresses stay zero.
    g = 9.81
    case = {
        "geometry": {"lower": [0, 0, 0], "upper": [0.05, 0.05, 0.05], "spacing": 0.01},
        "material": STEEL,
        "gravity": [0.0, 0.0, -g],
        "probes": {"corner": [0, 0, 0]},
        "time": {"end": 2e-4, "output_interval": 5e-5},
    }
    sim = Simulation(case)
    ds = sim.run(progress=False).to_dataset()
    t = ds.time.values
    assert_allclose(ds.probe_displacement.sel(probe="corner", component="z"), -0.5 * g * t ** 2,
                    rtol=1e-9, atol=1e-15)
    assert_allclose(ds.kinetic_energy, ds.gravity_work, rtol=1e-9, atol=1e-15)
    assert np.abs(sim.particles.stress).max() < 1e-3
