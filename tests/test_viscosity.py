"""The artificial viscosity's continuum equivalent, on which its default coefficient rests.

In an affine velocity field v = D x, Monaghan's viscosity (approaching pairs only) dissipates
per unit volume, in the continuum limit of the kernel sums (docs/method.md, "Artificial
viscosity"),

    eta [(tr D)^2 + 2 D:D] = 2 eta D':D' + zeta (tr D)^2,   eta = rho alpha c h / 10, zeta = 5 eta / 3,

where every pair approaches (any compression); a shear lets only half of them approach. The
default alpha = 0.3 (h = 1.2 dx) gives zeta = 0.06 rho c dx, the linear bulk viscosity that
explicit finite-element codes apply by default (Abaqus b_1 = 0.06, LS-DYNA Q2 = 0.06).
"""

import numpy as np
import pytest

from spectrum import block
from sphrc.config import load_case


def viscous_dissipation(D, alpha, shape=(12, 12, 12), dx=0.01):
    """Mean viscous power per unit volume (> 0) of the interior particles (more than 3 dx from
    every face, beyond the kernel's 2.4 dx reach) of an undeformed steel block moving as
    v = D x; the stress is left 0, so only the viscosity acts. Also rho, c and h."""
    sim = block(shape=shape, dx=dx)
    p = sim.particles
    inner = np.all((p.X > p.X.min(0) + 3 * dx) & (p.X < p.X.max(0) - 3 * dx), axis=1)
    p.x[:] = p.X
    p.v[:] = p.X @ np.asarray(D).T
    sim._update_deformation()
    p.P[:] = 0.0
    sim._pair_forces(np.ones(p.n), alpha, 0.0)
    density = -sim._av_power[inner] / p.vol[inner]
    assert np.ptp(density) <= 1e-9 * density.mean()  # the interior is uniform
    return density.mean(), p.rho0[0], sim.materials.c[0], sim.h


RATE = 10.0  # 1/s; the dissipation is quadratic in it


def test_viscosity_of_a_volumetric_compression_is_its_bulk_viscosity():
    # reference: zeta (tr D)^2 with zeta = 5 rho alpha c h / 30. Tolerance 4 %: the lattice sum
    # of the kernel's fourth moment and the 0.01 h^2 regulariser stand in for the integral
    # (measured -2.7 % at h = 1.2 dx)
    D = -RATE / 3 * np.eye(3)
    power, rho, c, h = viscous_dissipation(D, alpha=1.0)
    zeta = 5 * rho * c * h / 30
    np.testing.assert_allclose(power, zeta * np.trace(D) ** 2, rtol=0.04)


def test_viscosity_of_a_uniaxial_compression_adds_the_shear_part():
    # reference: eta [(tr D)^2 + 2 D:D] = 3 eta e^2 for D = diag(-e, 0, 0). Tolerance 8 %: the
    # cubic lattice's fourth moment is anisotropic, larger along its axes (measured +5.6 %)
    D = np.diag([-RATE, 0.0, 0.0])
    power, rho, c, h = viscous_dissipation(D, alpha=1.0)
    eta = rho * c * h / 10
    np.testing.assert_allclose(power, eta * (np.trace(D) ** 2 + 2 * np.sum(D * D)), rtol=0.08)


def test_viscosity_acts_only_on_approaching_pairs():
    # a pure shear (tr D = 0) lets half of the pairs approach: about half of 2 eta D:D
    # (measured 0.42 of it: on the cubic lattice the approaching pairs of an xy shear are
    # the diagonal ones, whose weight is smaller than average); opposite signs give the same
    D = RATE / 2 * np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    power, rho, c, h = viscous_dissipation(D, alpha=1.0)
    full = 2 * rho * c * h / 10 * np.sum(D * D)
    assert 0.35 < power / full < 0.55
    assert viscous_dissipation(-D, alpha=1.0)[0] == pytest.approx(power, rel=1e-9)


def test_default_coefficient_is_the_linear_bulk_viscosity_of_explicit_fe():
    # the schema's default alpha (no artificial_viscosity key in a case): its bulk viscosity in
    # units of rho c dx is the explicit-FE default b_1 = 0.06 within 5 % (alpha = 0.3 gives
    # 0.058; 6 % of critical damping in the highest mode of an element, Abaqus Analysis
    # User's Guide, "Bulk viscosity")
    case = load_case({"geometry": {"lower": [0, 0, 0], "upper": [0.1, 0.1, 0.1], "spacing": 0.01},
                      "material": {"model": "elastic", "density": 7850.0, "youngs_modulus": 2e11,
                                   "poisson_ratio": 0.3}, "time": {"end": 1e-3}})
    alpha = case["solver"]["artificial_viscosity"]["alpha"]
    dx = 0.01
    D = -RATE / 3 * np.eye(3)
    power, rho, c, h = viscous_dissipation(D, alpha=alpha, dx=dx)
    b1 = power / np.trace(D) ** 2 / (rho * c * dx)
    assert b1 == pytest.approx(0.06, rel=0.05)
