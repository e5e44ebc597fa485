"""Material table and point-wise constitutive updates.

The table turns the validated ``material`` section of a case into per-particle arrays that
the kernels read. Linear elasticity is the first model; its stress is advanced with the
Jaumann rate (model-notes section 1):

    dsigma/dt = lambda tr(D) I + 2 G D + W sigma - sigma W,

with D = sym(L) the rate of deformation and W = skew(L) the spin.
"""

from dataclasses import dataclass

import numpy as np
from numba import njit

MODELS = {"elastic": 0}


@dataclass
class ElasticConstants:
    """Per-particle elastic constants derived from E, nu, rho."""

    lam: np.ndarray  # Lame's first parameter, Pa
    G: np.ndarray  # shear modulus, Pa
    E: np.ndarray  # Young's modulus, Pa
    c: np.ndarray  # P-wave speed sqrt((K + 4G/3) / rho), m/s

    @classmethod
    def from_materials(cls, materials, index):
        """``materials`` is a list of validated material dicts, ``index`` (N,) picks one per particle."""
        E = np.array([m["youngs_modulus"] for m in materials])
        nu = np.array([m["poisson_ratio"] for m in materials])
        rho = np.array([m["density"] for m in materials])
        G = E / (2.0 * (1.0 + nu))
        lam = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu))
        c = np.sqrt((lam + 2.0 * G) / rho)
        return cls(lam[index], G[index], E[index], c[index])


def bar_wave_speed(material):
    """Slender-bar wave speed sqrt(E / rho), m/s."""
    return float(np.sqrt(material["youngs_modulus"] / material["density"]))


@njit(cache=True, inline="always")
def _elastic_jaumann(sig, L, lam, G, dt, out):
    """out = sigma + dt * (lambda tr(D) I + 2 G D + W sigma - sigma W)."""
    trd = L[0, 0] + L[1, 1] + L[2, 2]
    for a in range(3):
        for b in range(3):
            d = 0.5 * (L[a, b] + L[b, a])
            rot = 0.0
            for k in range(3):
                wak = 0.5 * (L[a, k] - L[k, a])
                wkb = 0.5 * (L[k, b] - L[b, k])
                rot += wak * sig[k, b] - sig[a, k] * wkb
            rate = 2.0 * G * d + rot
            if a == b:
                rate += lam * trd
            out[a, b] = sig[a, b] + dt * rate
