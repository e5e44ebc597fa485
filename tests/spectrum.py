"""Discrete stiffness of a small elastic block and its eigen-spectrum (zero-energy modes).

The stiffness K = -d f / d u of the SPH forces (stress divergence plus hourglass control) is
assembled column by column from the kernels at a small displacement, the mass-weighted
generalised eigenproblem K phi = w^2 M phi is solved, and each mode is tested for
smoothness: the fraction of its (mass-weighted) norm that lies in the span of polynomial
displacement fields of degree <= 3. Rough (hourglass) modes have almost none.
"""

import itertools

import numpy as np

from sphrc import tlsph
from sphrc.simulation import Simulation
from references import STEEL


def block(shape=(14, 6, 6), dx=0.01, correction="quadratic", hourglass=0.0, form="ganzenmueller"):
    n = np.asarray(shape)
    case = {"geometry": {"lower": [0, 0, 0], "upper": (n * dx).tolist(), "spacing": dx},
            "material": dict(STEEL), "time": {"end": 1e-3},
            "solver": {"gradient_correction": correction, "hourglass_coefficient": hourglass,
                       "hourglass_form": form,
                       "artificial_viscosity": {"alpha": 0.0, "beta": 0.0}}}
    return Simulation(case)


def place(sim, u):
    """Put the particles at displacement u, at rest, and update F."""
    p = sim.particles
    p.u[:] = u
    p.x[:] = p.X + u
    p.v[:] = 0.0
    sim._update_deformation()


def forces(sim, u):
    """Stress-divergence plus hourglass forces for the displacement field u (linear elastic)."""
    p = sim.particles
    place(sim, u)
    lam, G = sim.materials.params[0, 3], sim.materials.params[0, 4]
    eps = 0.5 * (p.F + p.F.transpose(0, 2, 1)) - np.eye(3)
    p.P[:] = 2 * G * eps + lam * np.trace(eps, axis1=1, axis2=2)[:, None, None] * np.eye(3)
    sim._pair_forces(np.ones(p.n), 0.0, 0.0)
    return sim.f_stress + p.f_hg


def stiffness(sim, amplitude=1e-9):
    n = sim.particles.n
    K = np.empty((3 * n, 3 * n))
    u = np.zeros((n, 3))
    for c in range(3 * n):
        u[:] = 0.0
        u.flat[c] = amplitude * sim.particles.spacing
        K[:, c] = -forces(sim, u).ravel() / (amplitude * sim.particles.spacing)
    return 0.5 * (K + K.T)


def smooth_basis(X, degree=3):
    """Orthonormal basis (mass-weighted with equal masses) of polynomial fields of degree <= 3."""
    Xs = (X - X.mean(axis=0)) / np.ptp(X, axis=0).max()
    monos = [np.prod(Xs ** np.array(e), axis=1) for e in itertools.product(range(degree + 1), repeat=3)
             if sum(e) <= degree]
    cols = []
    for m in monos:
        for k in range(3):
            f = np.zeros((len(X), 3))
            f[:, k] = m
            cols.append(f.ravel())
    Q, _ = np.linalg.qr(np.array(cols).T)
    return Q


def spectrum(sim):
    """Eigenvalues (ascending) of K / m and the smoothness of each mode."""
    K = stiffness(sim)
    m = sim.particles.mass[0]
    w2, phi = np.linalg.eigh(K / m)
    Q = smooth_basis(sim.particles.X)
    smooth = np.linalg.norm(Q.T @ phi, axis=0) ** 2
    return w2, phi, smooth, K / m


def odd_even(X, dx):
    """Checkerboard field (-1)^(i+j+k) along z, unit norm."""
    ijk = np.rint((X - X.min(axis=0)) / dx).astype(int)
    u = np.zeros_like(X)
    u[:, 2] = (-1.0) ** ijk.sum(axis=1)
    return (u / np.linalg.norm(u)).ravel()
