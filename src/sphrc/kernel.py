"""Cubic B-spline smoothing kernel in 3-D (paper eq. 4, read as in model-assumptions §1).

    W(q, h) = sigma / h^3 * { 2/3 - q^2 + q^3/2      0 <= q < 1
                            { (2 - q)^3 / 6          1 <= q < 2
                            { 0                      q >= 2

with q = r / h and the 3-D normalisation sigma = 3 / (2 pi); support radius 2h.
"""

import numpy as np

from .jit import kernel

SIGMA_3D = 3.0 / (2.0 * np.pi)
SUPPORT = 2.0  # support radius in units of h


@kernel(inline="always")
def _w(r, h):
    q = r / h
    if q < 1.0:
        f = 2.0 / 3.0 - q * q + 0.5 * q * q * q
    elif q < 2.0:
        t = 2.0 - q
        f = t * t * t / 6.0
    else:
        f = 0.0
    return SIGMA_3D / (h * h * h) * f


@kernel(inline="always")
def _dwdr(r, h):
    q = r / h
    if q < 1.0:
        f = -2.0 * q + 1.5 * q * q
    elif q < 2.0:
        t = 2.0 - q
        f = -0.5 * t * t
    else:
        f = 0.0
    return SIGMA_3D / (h * h * h * h) * f


@kernel()
def _w_array(r, h):
    out = np.empty_like(r)
    for k in range(r.size):
        out.flat[k] = _w(r.flat[k], h)
    return out


@kernel()
def _dwdr_array(r, h):
    out = np.empty_like(r)
    for k in range(r.size):
        out.flat[k] = _dwdr(r.flat[k], h)
    return out


def kernel(r, h):
    """W(r, h) of the 3-D cubic B-spline for distances ``r`` (array-like, m)."""
    return _w_array(np.asarray(r, dtype=np.float64), float(h))


def kernel_derivative(r, h):
    """dW/dr(r, h) of the 3-D cubic B-spline; the gradient is dW/dr * (x_i - x_j) / r."""
    return _dwdr_array(np.asarray(r, dtype=np.float64), float(h))
