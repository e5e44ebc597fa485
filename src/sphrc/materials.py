"""Material table and the point-wise constitutive update the SPH loop calls per particle.

Models (``material.model``): ``elastic`` (linear, Jaumann rate), ``steel`` (von Mises,
see steel.py) and ``concrete`` (Drucker-Prager + plane cap + orthotropic damage, see
concrete.py). Every model advances its stress with the Jaumann rate

    dsigma/dt = C : D + W sigma - sigma W,    D = sym(L), W = skew(L),

integrated as sigma_trial = Q sigma Q^T + dt C : D with the Hughes-Winget rotation
Q = (I - dt W / 2)^-1 (I + dt W / 2), which leaves every invariant unchanged under a rigid
rotation, followed by the model's return mapping. The effective strain rate is the largest absolute
principal value of D (equal to the applied rate in a uniaxial test): steel's SDIF and the recorded
rate. Concrete's CDIF takes the rate of compression -min(eig D), its TDIF the rate of extension
max(eig D) (concrete.py).
"""

from dataclasses import dataclass

import numpy as np

from .jit import kernel
from .concrete import CAP_COMPACTION, CAP_PRINTED, _concrete_update
from .config import ConfigError, elastic_moduli
from .linalg3 import _hughes_winget, _rotate, _sym_eigvals
from .state import (CONCRETE, MODEL_CODES, NPARAM, P_ALPHA, P_CAPLAW, P_CAPSCALE, P_CRATE, P_CURVE_EP, P_CURVE_S, P_E,
                    P_EPS_F, P_FC, P_FT, P_FY, P_G, P_GF, P_H, P_HBAND, P_HCAP, P_K, P_KDP,
                    P_LAM, P_NCURVE, P_NU, P_RHO, P_SHEAR, P_FRICTION, P_ROTATING, P_SRATE, P_TRATE, S_RATE, S_SEFF, STEEL)
from .steel import _steel_update


def concrete_defaults(mat):
    """Fill the concrete values derived from f'c (model-assumptions §3): f_t = 0.33 sqrt(f'c)
    MPa, E = 4700 sqrt(f'c) MPa, unless given."""
    fc_mpa = mat["compressive_strength"] / 1e6
    # plain floats: the material goes into the run's config, which checkpoints write as YAML
    mat.setdefault("tensile_strength", float(0.33 * np.sqrt(fc_mpa) * 1e6))
    mat.setdefault("youngs_modulus", float(4700.0 * np.sqrt(fc_mpa) * 1e6))
    return mat


def drucker_prager_constants(mat):
    """(alpha, k) of eq. (8) from the configured calibration (model-assumptions §3)."""
    fc = mat["compressive_strength"]
    if mat["dp_calibration"] == "tension":
        ft = mat["tensile_strength"]
        return 3 * (fc - ft) / (fc + ft), 2 * fc * ft / (fc + ft)
    if mat["dp_calibration"] == "triaxial":  # through f'c with the slope of sigma_1 = f'c + k_R sigma_3
        kr = mat["confinement_factor"]
        alpha = 3 * (kr - 1) / (kr + 2)
        return alpha, fc * (1 - alpha / 3)
    fbc = mat["biaxial_strength_ratio"] * fc
    alpha = 3 * (fbc - fc) / (2 * fbc - fc)
    return alpha, fc * (1 - alpha / 3)


def cap_constants(mat, K):
    """(law code, hcap, scale) of the cap (concrete.py): printed, h' = ``cap_height_factor`` f'c
    and c = ``cap_strain_scale``; compaction (Holmquist, Johnson & Cook 1993), onset at the
    mean pressure f'c / 3 (-I1 = f'c) and 3 H_p with the plastic modulus H_p = H K / (K - H)
    of the total-strain slope dp/dmu = H = ``compaction_modulus`` (checked below K)."""
    fc = mat["compressive_strength"]
    if mat["cap_hardening"] == "compaction":
        H = mat["compaction_modulus"]
        return CAP_COMPACTION, fc, 3 * H * K / (K - H)
    return CAP_PRINTED, mat["cap_height_factor"] * fc, mat["cap_strain_scale"]


def parameter_row(mat, spacing):
    """The table row of one validated material dict; ``spacing`` is the crack band width, m."""
    row = np.zeros(NPARAM)
    E, nu = mat["youngs_modulus"], mat["poisson_ratio"]
    row[P_E], row[P_NU], row[P_RHO] = E, nu, mat["density"]
    row[P_G], row[P_K], row[P_LAM] = elastic_moduli(E, nu)
    if mat["model"] == "steel":
        row[P_FY] = mat["yield_strength"]
        curve = mat.get("hardening_curve")
        if curve is None:  # linear hardening: one point (0, f_y) and the slope H
            row[P_NCURVE], row[P_H] = 1, mat["hardening_modulus"]
            row[P_CURVE_EP], row[P_CURVE_S] = 0.0, mat["yield_strength"]
        else:  # constant beyond the curve's last point
            n = len(curve["stress"])
            row[P_NCURVE], row[P_H] = n, 0.0
            row[P_CURVE_EP:P_CURVE_EP + n] = curve["plastic_strain"]
            row[P_CURVE_S:P_CURVE_S + n] = curve["stress"]
        row[P_EPS_F] = mat["fracture_strain"]
        row[P_SRATE] = float(mat["rate_effects"]["yield"])
    elif mat["model"] == "concrete":
        row[P_FC], row[P_FT] = mat["compressive_strength"], mat["tensile_strength"]
        row[P_ALPHA], row[P_KDP] = drucker_prager_constants(mat)
        row[P_CAPLAW], row[P_HCAP], row[P_CAPSCALE] = cap_constants(mat, row[P_K])
        row[P_GF] = mat["fracture_energy"]
        row[P_SHEAR] = mat["shear_retention"]
        row[P_FRICTION] = mat["crack_friction"]
        row[P_ROTATING] = float(mat["crack_frame"] == "rotating")
        row[P_CRATE] = float(mat["rate_effects"]["compression"])
        row[P_TRATE] = float(mat["rate_effects"]["tension"])
        limit = 2 * mat["fracture_energy"] * E / mat["tensile_strength"] ** 2
        if spacing >= limit:
            raise ConfigError(f"config key 'solver.crack_band_factor' gives a crack band of {spacing:.4g} m, "
                              f"not allowed with fracture_energy = {mat['fracture_energy']}: it must be "
                              f"below 2 G_f E / f_t^2 = {limit:.4g} m (else snap-back)")
        row[P_HBAND] = spacing
    return row


@dataclass
class MaterialTable:
    """Per-material model codes and parameter rows, and per-particle elastic constants."""

    model: np.ndarray  # (nmat,) int64 model codes
    params: np.ndarray  # (nmat, NPARAM)
    E: np.ndarray  # (N,) Young's modulus per particle, Pa
    c: np.ndarray  # (N,) P-wave speed sqrt((K + 4G/3) / rho) per particle, m/s

    @classmethod
    def build(cls, materials, index, spacing):
        """``materials``: validated material dicts; ``index`` (N,) picks one per particle."""
        params = np.array([parameter_row(m, spacing) for m in materials])
        model = np.array([MODEL_CODES[m["model"]] for m in materials], dtype=np.int64)
        c = np.sqrt((params[:, P_K] + 4.0 / 3.0 * params[:, P_G]) / params[:, P_RHO])
        return cls(model, params, params[index, P_E], c[index])


# 3x3 scratch matrices the point-wise update needs: its own 3, then the model's (concrete 9,
# steel 2)
WORK_MATRICES = 3 + 9


@kernel()
def _update_stress(model, prm, st, sig, L, dt, out, work):
    """out = sigma after one step of the particle's model; ``st`` (its state row) updated.

    ``work``: (WORK_MATRICES, 3, 3) scratch, so that no step allocates."""
    D = work[0]
    Wsp = work[1]
    for a in range(3):
        for b in range(3):
            D[a, b] = 0.5 * (L[a, b] + L[b, a])
            Wsp[a, b] = 0.5 * (L[a, b] - L[b, a])
    e0, _, e2 = _sym_eigvals(D)  # descending: e0 the fastest extension, e2 the fastest compression
    rate = max(abs(e0), abs(e2))
    st[S_RATE] = rate
    Q = work[2]
    _hughes_winget(Wsp, dt, Q)
    if model == STEEL:
        _steel_update(prm, st, sig, D, Q, rate, dt, out, work[3:])
    elif model == CONCRETE:
        _concrete_update(prm, st, sig, D, Q, max(-e2, 0.0), max(e0, 0.0), dt, out, work[3:])
    else:
        _rotate(sig, Q, out)
        trd = D[0, 0] + D[1, 1] + D[2, 2]
        for a in range(3):
            for b in range(3):
                out[a, b] += dt * 2.0 * prm[P_G] * D[a, b]
            out[a, a] += dt * prm[P_LAM] * trd
    if model != CONCRETE:
        for a in range(3):
            for b in range(3):
                st[S_SEFF + 3 * a + b] = out[a, b]
