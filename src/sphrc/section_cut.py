"""Internal forces at a cross-section x = const of the particle model (beam theory's N, V, M).

A cut takes the layer of continuum particles nearest the plane on its positive side (reference
positions) and the reinforcement elements that cross that layer's plane. Each particle stands
for the area A_i = V_i / s of the section (V_i its reference volume, s the lattice step along
x), so that

    N = sum_i sigma_xx,i A_i + sum_e N_e,       V = sum_i sigma_xz,i A_i,
    M = -sum_i sigma_xx,i A_i (z_i - z_c) - sum_e N_e (z_e - z_c),

with sigma the Cauchy stress, N_e the axial force of a bar element, z the current heights and
z_c the current area centroid of the layer: M is sagging positive (bottom fibre in tension),
taken about the moving section's centroid, and small rotations of the section are assumed. A
symmetry plane y = const doubles every sum (its mirror image carries the same forces).
"""

import numpy as np

from .neighbours import _reflect

_TOL = 0.25  # particles of one layer share their x within this share of the spacing


class SectionCut:
    """The particles, areas and bar elements of the cut at reference x = ``x_cut``."""

    def __init__(self, X, vol, active, spacing, planes, members, x_cut):
        cand = active & (X[:, 0] >= x_cut - _TOL * spacing)
        if not cand.any():
            raise ValueError(f"no particle at or beyond the section x = {x_cut} m")
        self.x = float(X[cand, 0].min())
        self.layer = np.flatnonzero(cand & (np.abs(X[:, 0] - self.x) < _TOL * spacing))
        beyond = active & (X[:, 0] > self.x + _TOL * spacing)
        below = active & (X[:, 0] < self.x - _TOL * spacing)
        if beyond.any():
            step = X[beyond, 0].min() - self.x
        elif below.any():
            step = self.x - X[below, 0].max()
        else:
            raise ValueError("a section cut needs two particle layers along x")
        self.area = vol[self.layer] / step
        planes = np.asarray(planes, float)
        self.mirror_y = 2.0 if np.isfinite(planes[1]) else 1.0
        planes = np.nan_to_num(planes)
        self.elements = np.zeros(0, dtype=np.int64)
        if members is not None:
            xa = X[members.elem_a, 0]
            xb = np.array([_reflect(X[b], m, planes, 0) for b, m in zip(members.elem_b, members.elem_mirror)])
            self.elements = np.flatnonzero((np.minimum(xa, xb) <= self.x) & (self.x < np.maximum(xa, xb)))

    def forces(self, x, stress, members):
        """(N, V, M) of the whole section: axial force (N, tension positive), shear force
        sum sigma_xz A (N) and bending moment (N m, sagging positive)."""
        i, A = self.layer, self.area
        z = x[i, 2]
        zc = float(A @ z / A.sum())
        sxx = stress[i, 0, 0] * A
        n, v, m = sxx.sum(), stress[i, 0, 2] @ A, -sxx @ (z - zc)
        if self.elements.size:
            e = self.elements
            fe = members.axial_force()[e]
            # an element's height: the mean of its nodes (a mirror image across x keeps z)
            ze = 0.5 * (x[members.elem_a[e], 2] + x[members.elem_b[e], 2])
            n += fe.sum()
            m -= fe @ (ze - zc)
        return self.mirror_y * np.array([n, v, m])
