"""Small 3x3 helpers for the jitted kernels (no allocation, no Python objects)."""

import numpy as np
from numba import njit


@njit(cache=True, inline="always")
def _det(a):
    return (a[0, 0] * (a[1, 1] * a[2, 2] - a[1, 2] * a[2, 1])
            - a[0, 1] * (a[1, 0] * a[2, 2] - a[1, 2] * a[2, 0])
            + a[0, 2] * (a[1, 0] * a[2, 1] - a[1, 1] * a[2, 0]))


@njit(cache=True, inline="always")
def _inv(a, out):
    """out = a^-1 by cofactors; returns det(a) (out is garbage when it is 0)."""
    d = _det(a)
    r = 1.0 / d if d != 0.0 else 0.0
    out[0, 0] = (a[1, 1] * a[2, 2] - a[1, 2] * a[2, 1]) * r
    out[0, 1] = (a[0, 2] * a[2, 1] - a[0, 1] * a[2, 2]) * r
    out[0, 2] = (a[0, 1] * a[1, 2] - a[0, 2] * a[1, 1]) * r
    out[1, 0] = (a[1, 2] * a[2, 0] - a[1, 0] * a[2, 2]) * r
    out[1, 1] = (a[0, 0] * a[2, 2] - a[0, 2] * a[2, 0]) * r
    out[1, 2] = (a[0, 2] * a[1, 0] - a[0, 0] * a[1, 2]) * r
    out[2, 0] = (a[1, 0] * a[2, 1] - a[1, 1] * a[2, 0]) * r
    out[2, 1] = (a[0, 1] * a[2, 0] - a[0, 0] * a[2, 1]) * r
    out[2, 2] = (a[0, 0] * a[1, 1] - a[0, 1] * a[1, 0]) * r
    return d


@njit(cache=True, inline="always")
def _matmul(a, b, out):
    for i in range(3):
        for j in range(3):
            out[i, j] = a[i, 0] * b[0, j] + a[i, 1] * b[1, j] + a[i, 2] * b[2, j]


@njit(cache=True, inline="always")
def _sym_eigvals(a):
    """Eigenvalues (descending) of a symmetric 3x3 matrix, trigonometric closed form
    (Smith 1961, Commun. ACM 4(4):168)."""
    p1 = a[0, 1] ** 2 + a[0, 2] ** 2 + a[1, 2] ** 2
    q = (a[0, 0] + a[1, 1] + a[2, 2]) / 3.0
    if p1 == 0.0:
        e0, e1, e2 = a[0, 0], a[1, 1], a[2, 2]
        hi = max(e0, max(e1, e2))
        lo = min(e0, min(e1, e2))
        return hi, e0 + e1 + e2 - hi - lo, lo
    p2 = (a[0, 0] - q) ** 2 + (a[1, 1] - q) ** 2 + (a[2, 2] - q) ** 2 + 2.0 * p1
    p = (p2 / 6.0) ** 0.5
    b00, b11, b22 = (a[0, 0] - q) / p, (a[1, 1] - q) / p, (a[2, 2] - q) / p
    b01, b02, b12 = a[0, 1] / p, a[0, 2] / p, a[1, 2] / p
    r = 0.5 * (b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02))
    r = min(max(r, -1.0), 1.0)  # round-off guard: the exact value lies in [-1, 1]
    phi = np.arccos(r) / 3.0
    e0 = q + 2.0 * p * np.cos(phi)
    e2 = q + 2.0 * p * np.cos(phi + 2.0 * np.pi / 3.0)
    return e0, 3.0 * q - e0 - e2, e2
