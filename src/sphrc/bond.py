"""Bond-slip laws between reinforcement and concrete.

``fib2010``: fib Model Code 2010, section 6.1.1 (eq. 6.1-1 to 6.1-4, Table 6.1-1), the
monotonic envelope

    tau = tau_max (s / s1)^alpha                      0 <= s <= s1
    tau = tau_max                                     s1 < s <= s2
    tau = tau_max - (tau_max - tau_f)(s - s2)/(s3 - s2)   s2 < s <= s3
    tau = tau_f                                       s > s3

with tau_max = 2.5 sqrt(f_ck) (pull-out failure, good bond), s1 = 1 mm, s2 = 2 mm,
s3 = clear rib spacing, alpha = 0.4, tau_f = 0.4 tau_max. Its slope is infinite at s = 0, so
below s0 = ``initial_slip`` the envelope is replaced by its secant (a linear start). Unloading
and reloading follow that initial stiffness, bounded by the envelope at the largest slip
reached.

``elastic``: tau = k s with k = ``stiffness`` E_c / d, the perfect-bond limit (a stiff spring).

The transverse relative displacement is resisted by a linear spring ``transverse_stiffness``
E_c ds per node (ASSUMED, of the order of the concrete's stiffness around the bar).
"""

import numpy as np

from .jit import kernel
from .config import ConfigError

ELASTIC_BOND, FIB2010 = 0, 1
LAWS = {"elastic": ELASTIC_BOND, "fib2010": FIB2010}
# parameter columns
BP_LAW, BP_K0, BP_TMAX, BP_S1, BP_S2, BP_S3, BP_ALPHA, BP_TF, BP_S0, BP_KPERP = range(10)
NBPARAM = 10


def bond_parameters(bond, concrete, diameter):
    """Parameter row of a validated ``bond`` dict for bars of ``diameter`` (m) in ``concrete``
    (a validated concrete material dict)."""
    row = np.zeros(NBPARAM)
    row[BP_LAW] = LAWS[bond["law"]]
    row[BP_KPERP] = bond["transverse_stiffness"]
    Ec = concrete["youngs_modulus"]
    if bond["law"] == "elastic":
        row[BP_K0] = bond["stiffness"] * Ec / diameter
        return row
    if "compressive_strength" not in concrete:
        raise ConfigError("config key 'bond.law' = 'fib2010' is not allowed with a material that has no "
                          "compressive_strength (the bond strength scales with sqrt(f_ck)); use law: elastic")
    fck = concrete["compressive_strength"] / 1e6
    tmax = bond["tau_max_factor"] * np.sqrt(fck) * 1e6
    row[BP_TMAX], row[BP_S1], row[BP_S2], row[BP_S3] = tmax, bond["s1"], bond["s2"], bond["s3"]
    row[BP_ALPHA], row[BP_TF], row[BP_S0] = bond["alpha"], bond["tau_f_ratio"] * tmax, bond["initial_slip"]
    row[BP_K0] = _envelope(bond["initial_slip"], row) / bond["initial_slip"]
    return row


@kernel()
def _envelope(s, p):
    """Monotonic bond stress at slip s >= 0, Pa."""
    if p[BP_LAW] == ELASTIC_BOND:
        return p[BP_K0] * s
    if s <= p[BP_S0]:
        return p[BP_TMAX] * (p[BP_S0] / p[BP_S1]) ** p[BP_ALPHA] * s / p[BP_S0]
    if s <= p[BP_S1]:
        return p[BP_TMAX] * (s / p[BP_S1]) ** p[BP_ALPHA]
    if s <= p[BP_S2]:
        return p[BP_TMAX]
    if s <= p[BP_S3]:
        return p[BP_TMAX] - (p[BP_TMAX] - p[BP_TF]) * (s - p[BP_S2]) / (p[BP_S3] - p[BP_S2])
    return p[BP_TF]


@kernel()
def _bond_tau(s, st, p):
    """Bond stress at slip s; ``st`` holds (largest |s|, tau, s) of the last step, updated."""
    if p[BP_LAW] == ELASTIC_BOND:
        tau = p[BP_K0] * s
    elif abs(s) >= st[0]:
        st[0] = abs(s)
        tau = _envelope(abs(s), p) * (1.0 if s >= 0.0 else -1.0)
    else:
        cap = _envelope(st[0], p)
        tau = min(max(st[1] + p[BP_K0] * (s - st[2]), -cap), cap)
    return tau


def bond_envelope(s, bond, concrete, diameter):
    """The monotonic bond stress (Pa) at slips ``s`` (m) of a bond dict (for tests, figures)."""
    p = bond_parameters(bond, concrete, diameter)
    return np.array([_envelope(abs(x), p) * np.sign(x) for x in np.atleast_1d(s)])
