"""Dynamic increase factors of strength (paper section 3.1, model-assumptions §4).

Concrete in compression (Bischoff & Perry 1991), eq. (14), with f_cu in MPa:
    CDIF = (rate / 30e-6)^(1.026 eta)          rate <= 30 / s
    CDIF = gamma rate^(1/3)                    rate >  30 / s
    eta = 1 / (5 + 3 f_cu / 4),  log10 gamma = 6.156 eta - 0.49
Concrete in tension (Zhou & Hao 2008), eq. (15), f' = 10 MPa:
    TDIF = (rate / 3e-6)^(1.016 theta)         rate <= 30 / s
    TDIF = beta (rate / 3e-6)^(1/3)            rate >  30 / s
    theta = 1 / (10 + 6 f_cu / f'),  log10 beta = 7.11 theta - 2.33
Steel (Malvar & Crawford 1998), eq. (16):
    SDIF = (rate / 1e-4)^a,  a = 0.074 - 0.040 fy / 414 MPa
All are clipped below at 1 (never a reduction below the quasi-static rate).
"""

import numpy as np

from .jit import kernel

TRANSITION_RATE = 30.0  # 1/s


@kernel()
def _cdif(rate, fcu_mpa):
    if rate <= 30e-6:
        return 1.0
    eta = 1.0 / (5.0 + 3.0 * fcu_mpa / 4.0)
    if rate <= TRANSITION_RATE:
        d = (rate / 30e-6) ** (1.026 * eta)
    else:
        d = 10.0 ** (6.156 * eta - 0.49) * rate ** (1.0 / 3.0)
    return max(d, 1.0)


@kernel()
def _tdif(rate, fcu_mpa):
    if rate <= 3e-6:
        return 1.0
    theta = 1.0 / (10.0 + 6.0 * fcu_mpa / 10.0)
    if rate <= TRANSITION_RATE:
        d = (rate / 3e-6) ** (1.016 * theta)
    else:
        d = 10.0 ** (7.11 * theta - 2.33) * (rate / 3e-6) ** (1.0 / 3.0)
    return max(d, 1.0)


@kernel()
def _sdif(rate, fy):
    if rate <= 1e-4:
        return 1.0
    a = 0.074 - 0.040 * fy / 414e6
    return max((rate / 1e-4) ** a, 1.0)


def compression_dif(rate, fcu_mpa):
    """CDIF of concrete at strain rate(s) ``rate`` (1/s); f_cu in MPa."""
    return np.vectorize(_cdif)(np.asarray(rate, float), float(fcu_mpa))


def tension_dif(rate, fcu_mpa):
    """TDIF of concrete at strain rate(s) ``rate`` (1/s); f_cu in MPa."""
    return np.vectorize(_tdif)(np.asarray(rate, float), float(fcu_mpa))


def steel_dif(rate, fy):
    """SDIF of reinforcing steel of static yield strength ``fy`` (Pa)."""
    return np.vectorize(_sdif)(np.asarray(rate, float), float(fy))
