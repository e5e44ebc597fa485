"""Small 3x3 helpers for the jitted kernels (no allocation, no Python objects)."""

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
