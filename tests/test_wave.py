"""Elastic wave speed in a slender bar (model-assumptions §7)."""

import numpy as np

from references import STEEL
from sphrc.simulation import Simulation


def test_slender_bar_wave_speed():
    # reference: a long-wavelength pulse in a slender bar travels at c0 = sqrt(E / rho)
    # (5048 m/s for steel). Tolerance 3 % (acceptance); lateral inertia (Pochhammer-Chree)
    # slows a pulse of width w = 6 bar widths by ~ nu^2 pi^2 (a / 2w)^2 ~ 0.1 %.
    dx, width, L = 2.5e-3, 10e-3, 0.4
    c0 = np.sqrt(STEEL["youngs_modulus"] / STEEL["density"])
    case = {
        "geometry": {"lower": [0, 0, 0], "upper": [L, width, width], "spacing": dx},
        "material": STEEL,
        "solver": {"artificial_viscosity": {"alpha": 0.0, "beta": 0.0}},
        "time": {"end": 0.16 / c0, "output_interval": 0.16 / c0},
    }
    sim = Simulation(case)
    X = sim.particles.X
    x0, w = 0.1, 0.03
    sim.particles.v[:, 0] = 1.0 * np.exp(-(((X[:, 0] - x0) / w) ** 2))
    layers = np.unique(X[:, 0])
    times, peaks = [], []
    for t_target in np.linspace(0.04, 0.16, 7) / c0:
        while sim.time < t_target:
            sim.step()
        vx = np.array([sim.particles.v[X[:, 0] == xl, 0].mean() for xl in layers])
        right = layers > x0
        k = np.argmax(np.where(right, vx, -np.inf))
        # parabola through the three layers around the maximum
        y0, y1, y2 = vx[k - 1], vx[k], vx[k + 1]
        shift = 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2)
        times.append(sim.time)
        peaks.append(layers[k] + shift * dx)
    speed = np.polyfit(times, peaks, 1)[0]
    assert abs(speed / c0 - 1) < 0.03, f"wave speed {speed:.0f} m/s vs c0 = {c0:.0f} m/s"
