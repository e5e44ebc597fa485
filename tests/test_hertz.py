"""Rigid sphere striking an elastic block against Hertz theory (model-assumptions §7)."""

import numpy as np
import pytest

from sphrc.simulation import Simulation

pytestmark = pytest.mark.slow  # sphere-on-block impacts at several penalty stiffnesses

E, NU, RHO = 1e9, 0.3, 1000.0
R, V, DX = 0.05, 5.0, 1e-3
A = 5 * DX  # Hertz contact radius: the patch spans five spacings (acceptance)
W = A ** 2 / R  # maximum indentation
K = 4 / 3 * E / (1 - NU ** 2) * np.sqrt(R)
MASS = 4 * K * W ** 2.5 / (5 * V ** 2)  # the sphere mass that gives that indentation
F_HERTZ = K * W ** 1.5
T_HERTZ = 2.943 * W / V


def strike(half_width, kappa, dx=DX, surface="particles", gap=DX / 2):
    """Quarter model of a block (half-width = depth) with a fixed base; sphere at the corner
    of the symmetry planes, ``gap`` above the block's face, contact on ``surface``. Returns
    (force history on the sphere, times, simulation)."""
    case = {
        "geometry": {"lower": [0, 0, -half_width], "upper": [half_width, half_width, 0], "spacing": dx},
        "material": {"density": RHO, "youngs_modulus": E, "poisson_ratio": NU},
        "symmetry": {"x": 0.0, "y": 0.0},
        "fixed": [{"lower": [-1, -1, -half_width], "upper": [1, 1, -half_width + dx]}],
        "spheres": [{"name": "ball", "center": [0, 0, R + gap], "radius": R, "mass": MASS / 4,
                     "velocity": [0, 0, -V]}],
        "solver": {"contact_stiffness": kappa, "contact_surface": surface},
        "time": {"end": 1.3 * T_HERTZ, "output_interval": T_HERTZ / 200},
    }
    sim = Simulation(case)
    ds = sim.run(progress=False).to_dataset()
    force = -4 * ds.wall_force.sel(wall="ball", component="z").values  # whole sphere, upwards
    return force, ds, sim


@pytest.fixture(scope="module")
def hertz_run():
    return strike(0.03, 10.0)


def test_peak_force_and_duration(hertz_run):
    # reference: Hertz, F_max = k w_max^1.5, contact time 2.943 w_max / V. Tolerances 10 % and
    # 15 % (acceptance). The block is 6 contact radii wide and deep on a fixed base, so it is
    # a little stiffer than a half-space: measured +5 % / -5 % (+10 % / -8 % at 4 radii).
    force, ds, _ = hertz_run
    t = ds.time.values[force > 0]
    assert abs(force.max() / F_HERTZ - 1) < 0.10
    assert abs((t.max() - t.min()) / T_HERTZ - 1) < 0.15


def test_impulse_equals_striker_momentum_change(hertz_run):
    # the recorded contact impulse equals the sphere's momentum change within 1 % (acceptance)
    force, ds, sim = hertz_run
    ball = sim.rigid[0]
    impulse = -float(ds.wall_impulse.sel(wall="ball", component="z")[-1])  # on the sphere
    assert abs(impulse / (ball.mass * (ball.velocity[2] + V)) - 1) < 0.01
    # nearly elastic: the sphere rebounds with over 95 % of its speed
    assert ball.velocity[2] > 0.95 * V


def test_result_does_not_hinge_on_penalty_stiffness():
    # the peak force converges as the penalty stiffness grows: kappa = 10 and 30 agree within
    # 2 % (measured 0.2 %; kappa = 1 is some 3 % softer). On a block of 3 contact radii, which
    # is stiffer than a half-space (+16 % on Hertz) but the same for both stiffnesses
    peaks = [strike(0.015, kappa)[0].max() for kappa in (10.0, 30.0)]
    assert abs(peaks[0] / peaks[1] - 1) < 0.02


def test_face_contact_converges_from_two_spacings_per_contact_radius():
    # the face contact (contact_points.py) on a block of 3 contact radii, the sphere touching
    # the face: the peak force with the patch resolved by 2 spacings (dx = 2.5 mm) lies within
    # 5 % of the one with 5 spacings (1 mm), and at 1 mm face points and particle spheres agree
    # within 1 % (measured -2.6 % and -0.2 %); the sphere rebounds with over 95 % of its speed
    # at both spacings (nearly elastic; measured 97.5 and 98.9 %)
    runs = {(dx, surface): strike(0.015, 10.0, dx, surface, gap=0.0)
            for dx, surface in ((0.0025, "faces"), (DX, "faces"), (DX, "particles"))}
    coarse, fine, particles = (runs[key][0].max() for key in runs)
    assert abs(coarse / fine - 1) < 0.05
    assert abs(fine / particles - 1) < 0.01
    for dx in (0.0025, DX):
        assert runs[dx, "faces"][2].rigid[0].velocity[2] > 0.95 * V
