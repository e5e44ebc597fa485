"""Kernels of the two-degree-of-freedom drop-weight model (see reduced.py).

Mass 1 (the weight, displacement u1) and mass 2 (the beam's equivalent mass, u2, the mid-span
deflection) are joined by the local contact spring F_c(u1 - u2) >= 0; the beam spring R(u2)
holds mass 2 (both downwards positive):

    m1 u1'' = m1 g - F_c,        m2 u2'' = F_c - R.

Both springs follow a tabulated monotonic backbone (piecewise linear, constant beyond its last
point) and unload linearly: the beam with its elastic stiffness (reverse yield at minus the
last backbone force), the contact with a stiffness tabulated against the largest indentation
reached, and it carries no tension. Central differences (leapfrog) with a fixed step.
"""

import numpy as np
from numba import prange

from .jit import kernel
from .dif import _sdif

# columns of the measurement row a run returns
PEAK, TIME_TO_PEAK, RESIDUAL, PEAK_FORCE, IMPULSE, END_TIME, STEPS = range(7)
NOUT = 7


@kernel()
def _interp(x, xs, ys):
    """Piecewise-linear y(x) through (xs, ys), constant outside [xs[0], xs[-1]]."""
    if x <= xs[0]:
        return ys[0]
    n = xs.shape[0]
    if x >= xs[n - 1]:
        return ys[n - 1]
    k = 1
    while xs[k] < x:
        k += 1
    w = (x - xs[k - 1]) / (xs[k] - xs[k - 1])
    return ys[k - 1] + w * (ys[k] - ys[k - 1])


@kernel()
def _run(m1, v0, m2, g, cd, cf, ck, bd, bf, kb, rate_per_velocity, fy, dt, t_max, hist, every):
    """One drop from first contact until the weight leaves the rebounding beam (or ``t_max``);
    a second impact of the falling weight is not followed. Returns the measurement row; ``hist`` (rows: t, u1, u2, v1, v2, F_c, R)
    is filled every ``every`` steps while it has rows. The residual is the beam spring's
    plastic offset, the centre of its undamped free vibration."""
    out = np.zeros(NOUT)
    u1 = u2 = 0.0
    v1, v2 = v0, 0.0
    dp = up = dmax = 0.0  # contact plastic indentation, beam plastic offset, largest indentation
    r_last = bf[bf.shape[0] - 1]
    t = 0.0
    step = 0
    row = 0
    while True:
        # contact spring
        d = u1 - u2
        if d > dmax:
            dmax = d
        kc = _interp(dmax, cd, ck)
        fc = kc * (d - dp)
        cap = _interp(d, cd, cf)
        if fc > cap:
            fc = cap
            dp = d - cap / kc
        if fc < 0.0:
            fc = 0.0
        # beam spring, resistance raised by the steel DIF at the estimated bar strain rate
        scale = 1.0
        if rate_per_velocity > 0.0:
            scale = _sdif(rate_per_velocity * abs(v2), fy)
        r = kb * (u2 - up)
        cap = _interp(u2, bd, bf) * scale
        if r > cap:
            r = cap
            up = u2 - cap / kb
        elif r < -r_last * scale:
            r = -r_last * scale
            up = u2 + r_last * scale / kb
        # measurements
        if u2 > out[PEAK]:
            out[PEAK] = u2
            out[TIME_TO_PEAK] = t
        if fc > out[PEAK_FORCE]:
            out[PEAK_FORCE] = fc
        if row < hist.shape[0] and step % every == 0:
            hist[row, 0], hist[row, 1], hist[row, 2], hist[row, 3] = t, u1, u2, v1
            hist[row, 4], hist[row, 5], hist[row, 6] = v2, fc, r
            row += 1
        if (v2 < 0.0 and fc == 0.0 and v1 < v2) or t >= t_max:  # the weight leaves the rebounding beam
            break
        out[IMPULSE] += fc * dt
        v1 += (g - fc / m1) * dt
        v2 += (fc - r) / m2 * dt
        u1 += v1 * dt
        u2 += v2 * dt
        t += dt
        step += 1
    out[RESIDUAL] = up
    out[END_TIME] = t
    out[STEPS] = step
    return out


@kernel(parallel=True)
def _sweep(m1, v0, m2, g, cd, cf, ck, bd, bf, kb, rate_per_velocity, fy, dt, t_max):
    """_run for every (m1[i], v0[i]) pair, in parallel; rows of measurements."""
    n = m1.shape[0]
    out = np.empty((n, NOUT))
    none = np.empty((0, 7))
    for i in prange(n):
        out[i] = _run(m1[i], v0[i], m2, g, cd, cf, ck, bd, bf, kb, rate_per_velocity, fy, dt[i], t_max, none, 1)
    return out
