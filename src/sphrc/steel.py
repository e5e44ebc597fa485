"""Reinforcing steel: von Mises plasticity with isotropic hardening (model-assumptions §5).

    f = q - sigma_y(eps_p_eq),   q = sqrt(3/2 s:s)

with sigma_y = f_y SDIF + H eps_p_eq (linear hardening) or a piecewise-linear flow-stress
curve (``hardening_curve``) raised by the same rate increase (SDIF - 1) f_y. Radial return:
q_trial - 3G d eps_p_eq = sigma_y(eps_p_eq + d eps_p_eq), solved exactly segment by segment
(_plastic_increment; the bars' uniaxial update uses the same with E for 3G). Beyond the fracture strain the particle
carries no stress any more (recorded as failed).
"""

import numpy as np

from .jit import kernel
from .dif import _sdif
from .linalg3 import _contract, _rotate
from .state import (P_CURVE_EP, P_CURVE_S, P_EPS_F, P_FY, P_G, P_H, P_K, P_NCURVE, P_SRATE, S_DIF_C,
                    S_EPSP, S_EQPS, S_FAILED, S_WP)


@kernel(inline="always")
def _segment(prm, k):
    """(start strain, start stress, slope, end strain) of segment k of the flow-stress curve;
    the last runs on with the slope P_H (H of linear hardening, 0 after a curve)."""
    e0, s0 = prm[P_CURVE_EP + k], prm[P_CURVE_S + k]
    if k + 1 < int(prm[P_NCURVE]):
        e1 = prm[P_CURVE_EP + k + 1]
        return e0, s0, (prm[P_CURVE_S + k + 1] - s0) / (e1 - e0), e1
    return e0, s0, prm[P_H], np.inf


@kernel(inline="always")
def _segment_of(prm, eqps):
    """Index of the curve segment that holds the equivalent plastic strain ``eqps``."""
    k = 0
    while k + 1 < int(prm[P_NCURVE]) and prm[P_CURVE_EP + k + 1] <= eqps:
        k += 1
    return k


@kernel(inline="always")
def _flow_stress(prm, eqps, sdif):
    """sigma_y at the equivalent plastic strain ``eqps``: the curve plus (SDIF - 1) f_y."""
    e0, s0, h, _ = _segment(prm, _segment_of(prm, eqps))
    return s0 + h * (eqps - e0) + (sdif - 1.0) * prm[P_FY]


@kernel(inline="always")
def _plastic_increment(prm, eqps, q, c, sdif):
    """d eps_p >= 0 with q - c d eps_p = sigma_y(eqps + d eps_p), for q above sigma_y(eqps):
    c = 3G for von Mises, E for a bar. The left side falls and sigma_y rises with d eps_p, so
    the root lies on the first segment whose own solution does not pass its end."""
    n = int(prm[P_NCURVE])
    q_static = q - (sdif - 1.0) * prm[P_FY]
    k = _segment_of(prm, eqps)
    while True:
        e0, s0, h, e1 = _segment(prm, k)
        d = (q_static - s0 - h * (eqps - e0)) / (c + h)
        if eqps + d <= e1 or k + 1 >= n:
            return d
        k += 1


@kernel()
def _steel_update(prm, st, sig, D, Q, rate, dt, out, work):
    """One step of the steel model (see module docstring); ``st`` is updated in place,
    Q is the step's incremental rotation, ``work`` (2+, 3, 3) scratch."""
    if st[S_FAILED] > 0.0:
        for a in range(3):
            for b in range(3):
                out[a, b] = 0.0
        return
    G, K = prm[P_G], prm[P_K]
    sdif = _sdif(rate, prm[P_FY]) if prm[P_SRATE] > 0 else 1.0
    st[S_DIF_C] = sdif
    trd = D[0, 0] + D[1, 1] + D[2, 2]
    tr = work[0]
    _rotate(sig, Q, tr)
    for a in range(3):
        for b in range(3):
            tr[a, b] += dt * 2.0 * G * (D[a, b] - (trd / 3.0 if a == b else 0.0))
        tr[a, a] += dt * K * trd
    p = (tr[0, 0] + tr[1, 1] + tr[2, 2]) / 3.0
    s = work[1]
    for a in range(3):
        for b in range(3):
            s[a, b] = tr[a, b] - (p if a == b else 0.0)
    q = np.sqrt(1.5 * _contract(s, s))
    ratio = 1.0
    if q > _flow_stress(prm, st[S_EQPS], sdif):
        deq = _plastic_increment(prm, st[S_EQPS], q, 3.0 * G, sdif)
        ratio = 1.0 - 3.0 * G * deq / q
        for a in range(3):
            for b in range(3):
                st[S_EPSP + 3 * a + b] += 1.5 * deq * s[a, b] / q
        st[S_EQPS] += deq
        st[S_WP] += (q - 3.0 * G * deq) * deq  # the returned stress sigma_y(eps_p_new) times the increment
        if st[S_EQPS] > prm[P_EPS_F]:
            st[S_FAILED] = 1.0
            ratio = 0.0
            p = 0.0
    for a in range(3):
        for b in range(3):
            out[a, b] = ratio * s[a, b]
        out[a, a] += p
