"""Independent reference answers used by the tests (beam theory, wave speeds)."""

import numpy as np
import scipy.linalg as sl

STEEL = {"density": 7850.0, "youngs_modulus": 2.0e11, "poisson_ratio": 0.3}

# first free-free bending mode of an Euler-Bernoulli beam: beta L and the mode shape
FREE_FREE_BETA = 4.730041


def free_free_mode(xi):
    """Euler-Bernoulli free-free first bending mode at xi = x / L (not normalised)."""
    b = FREE_FREE_BETA
    s = (np.cosh(b) - np.cos(b)) / (np.sinh(b) - np.sin(b))
    return np.cosh(b * xi) + np.cos(b * xi) - s * (np.sinh(b * xi) + np.sin(b * xi))


def timoshenko_free_free_frequency(E, nu, rho, b, d, L, elements=800):
    """First bending frequency (Hz) of a free-free rectangular Timoshenko beam.

    Independent 1-D finite-element model: linear two-node elements with one-point (reduced)
    shear integration, consistent mass with rotary inertia, Cowper's shear coefficient
    10(1+nu)/(12+11nu). 800 elements converge the frequency to better than 1e-5.
    The first two eigenvalues are the rigid-body modes; the third is the first bending mode.
    """
    G = E / (2 * (1 + nu))
    A, I = b * d, b * d ** 3 / 12
    kappa = 10 * (1 + nu) / (12 + 11 * nu)
    le = L / elements
    ndof = 2 * elements + 2
    K = np.zeros((ndof, ndof))
    M = np.zeros((ndof, ndof))
    Bb = np.array([0, -1 / le, 0, 1 / le])
    Bs = np.array([-1 / le, -0.5, 1 / le, -0.5])
    Ke = E * I * le * np.outer(Bb, Bb) + kappa * G * A * le * np.outer(Bs, Bs)
    Nl = np.array([[2, 1], [1, 2]]) * le / 6
    for e in range(elements):
        idx = np.arange(2 * e, 2 * e + 4)
        K[np.ix_(idx, idx)] += Ke
        M[np.ix_(idx[[0, 2]], idx[[0, 2]])] += rho * A * Nl
        M[np.ix_(idx[[1, 3]], idx[[1, 3]])] += rho * I * Nl
    w2 = sl.eigh(K, M, eigvals_only=True, subset_by_index=[2, 2])[0]
    return np.sqrt(w2) / (2 * np.pi)


def euler_bernoulli_free_free_frequency(E, rho, d, L):
    """First bending frequency (Hz) of a free-free Euler-Bernoulli beam of depth d."""
    return FREE_FREE_BETA ** 2 / (2 * np.pi) * np.sqrt(E * d ** 2 / (12 * rho)) / L ** 2


def zero_crossings(t, y):
    """Times at which y changes sign, by linear interpolation."""
    k = np.nonzero(y[:-1] * y[1:] < 0)[0]
    return t[k] + (t[k + 1] - t[k]) * y[k] / (y[k] - y[k + 1])
