"""Neighbour relations: a cell-linked list over the reference configuration.

The total-Lagrangian formulation evaluates every kernel in the reference configuration, so
the interaction partners of each particle are fixed at t = 0 (the paper's scheme step (i)): the
list is built once, in O(N) with a cell-linked list, and stays exact for the whole run.

Symmetry planes are handled by mirror images (model-assumptions §2). A neighbour entry is a
pair (j, m) where the bit mask m says across which planes (bit 0: x, 1: y, 2: z) particle j is
reflected; m = 0 is j itself. Images are never stored as particles.
"""

from dataclasses import dataclass

import numpy as np
from numba import prange

from .jit import kernel
from .kernel import SUPPORT, _dwdr, _w


@dataclass
class NeighbourList:
    """Compressed-row neighbour list with per-pair reference kernel values."""

    offsets: np.ndarray  # (N + 1,) int64: pairs of particle i are offsets[i]:offsets[i+1]
    j: np.ndarray  # (M,) int32 neighbour index
    mirror: np.ndarray  # (M,) int8 reflection mask of the neighbour
    w0: np.ndarray  # (M,) W(|X_i - X_j|, h), 1/m^3
    grad0: np.ndarray  # (M, 3) grad_i W(X_i - X_j, h) in the reference configuration, 1/m^4

    @property
    def pairs(self):
        return self.j.size

    def counts(self):
        return np.diff(self.offsets)

    def restricted(self, keep):
        """The list with only the pairs whose two particles are both in ``keep`` (bool, N);
        the other particles keep empty rows."""
        i = np.repeat(np.arange(self.offsets.size - 1), self.counts())
        sel = keep[i] & keep[self.j]
        offsets = np.concatenate([[0], np.cumsum(np.bincount(i[sel], minlength=keep.size))])
        return NeighbourList(offsets.astype(np.int64), self.j[sel], self.mirror[sel], self.w0[sel],
                             self.grad0[sel])


@kernel(inline="always")
def _reflect(x, m, planes, k):
    """Component k of the image of point x across the planes selected by mask m."""
    if (m >> k) & 1:
        return 2.0 * planes[k] - x[k]
    return x[k]


@kernel(inline="always")
def _sign(m, k):
    return -1.0 if (m >> k) & 1 else 1.0


@kernel()
def _bin(X, lo, cell, dims):
    n = X.shape[0]
    ncell = dims[0] * dims[1] * dims[2]
    cid = np.empty(n, dtype=np.int64)
    for i in range(n):
        c = np.empty(3, dtype=np.int64)
        for k in range(3):
            c[k] = min(max(int((X[i, k] - lo[k]) / cell), 0), dims[k] - 1)
        cid[i] = (c[0] * dims[1] + c[1]) * dims[2] + c[2]
    start = np.zeros(ncell + 1, dtype=np.int64)
    for i in range(n):
        start[cid[i] + 1] += 1
    for c in range(ncell):
        start[c + 1] += start[c]
    fill = start[:-1].copy()
    order = np.empty(n, dtype=np.int64)
    for i in range(n):
        order[fill[cid[i]]] = i
        fill[cid[i]] += 1
    return start, order


@kernel(parallel=True)
def _search(X, h, lo, cell, dims, start, order, codes, planes, offsets, out_j, out_m, out_w, out_g, count_only):
    """Two-pass search: with count_only, fill offsets[i+1] with the pair count of particle i."""
    n = X.shape[0]
    rc = SUPPORT * h
    rc2 = rc * rc
    tiny = 1e-12 * h
    for i in prange(n):
        k = offsets[i]
        cnt = 0
        q = np.empty(3)
        for ic in range(codes.size):
            m = codes[ic]
            skip = False
            for a in range(3):
                q[a] = _reflect(X[i], m, planes, a)
                if (m >> a) & 1 and abs(q[a] - X[i, a]) > 2.0 * rc:
                    skip = True
            if skip:
                continue
            c0 = int(np.floor((q[0] - lo[0]) / cell))
            c1 = int(np.floor((q[1] - lo[1]) / cell))
            c2 = int(np.floor((q[2] - lo[2]) / cell))
            for a0 in range(max(c0 - 1, 0), min(c0 + 2, dims[0])):
                for a1 in range(max(c1 - 1, 0), min(c1 + 2, dims[1])):
                    for a2 in range(max(c2 - 1, 0), min(c2 + 2, dims[2])):
                        c = (a0 * dims[1] + a1) * dims[2] + a2
                        for s in range(start[c], start[c + 1]):
                            j = order[s]
                            d0 = q[0] - X[j, 0]
                            d1 = q[1] - X[j, 1]
                            d2 = q[2] - X[j, 2]
                            r2 = d0 * d0 + d1 * d1 + d2 * d2
                            if r2 >= rc2:
                                continue
                            r = np.sqrt(r2)
                            if r < tiny:  # j itself, or an image lying on top of i
                                continue
                            if count_only:
                                cnt += 1
                                continue
                            # |X_i - R(X_j)| = |R(X_i) - X_j|; the gradient wrt X_i of the
                            # image pair is the reflection of (q - X_j) back to i's side.
                            dwr = _dwdr(r, h) / r
                            out_j[k] = j
                            out_m[k] = m
                            out_w[k] = _w(r, h)
                            out_g[k, 0] = dwr * d0 * _sign(m, 0)
                            out_g[k, 1] = dwr * d1 * _sign(m, 1)
                            out_g[k, 2] = dwr * d2 * _sign(m, 2)
                            k += 1
        if count_only:
            offsets[i + 1] = cnt


def mirror_codes(planes):
    """All reflection masks for the active planes (NaN = no plane), 0 first."""
    active = [k for k in range(3) if np.isfinite(planes[k])]
    codes = {0}
    for k in active:
        codes |= {c | (1 << k) for c in codes}
    return np.array(sorted(codes), dtype=np.int64)


def build_neighbours(X, h, planes=(np.nan, np.nan, np.nan)):
    """Neighbour list of the points X (N, 3) within 2h, including mirror images across planes.

    ``planes`` gives the x, y and z positions of symmetry planes (NaN: none).
    """
    X = np.ascontiguousarray(X, dtype=np.float64)
    planes = np.asarray(planes, dtype=np.float64)
    cell = SUPPORT * h
    lo = X.min(axis=0) - 1e-9
    dims = np.maximum(np.ceil((X.max(axis=0) - lo) / cell).astype(np.int64), 1)
    start, order = _bin(X, lo, cell, dims)
    codes = mirror_codes(planes)
    safe_planes = np.nan_to_num(planes)
    offsets = np.zeros(X.shape[0] + 1, dtype=np.int64)
    dummy_i = np.empty(0, dtype=np.int32)
    dummy_m = np.empty(0, dtype=np.int8)
    dummy_f = np.empty(0)
    dummy_g = np.empty((0, 3))
    _search(X, h, lo, cell, dims, start, order, codes, safe_planes, offsets,
            dummy_i, dummy_m, dummy_f, dummy_g, True)
    offsets = np.cumsum(offsets)
    m = int(offsets[-1])
    out_j = np.empty(m, dtype=np.int32)
    out_m = np.empty(m, dtype=np.int8)
    out_w = np.empty(m)
    out_g = np.empty((m, 3))
    _search(X, h, lo, cell, dims, start, order, codes, safe_planes, offsets,
            out_j, out_m, out_w, out_g, False)
    return NeighbourList(offsets, out_j, out_m, out_w, out_g)


@kernel(parallel=True)
def _reverse(offsets, nbr, mirror):
    """For each pair k = (i, j, m) the index of (j, i, m) in j's list (-1 if absent)."""
    n = offsets.size - 1
    rev = np.full(nbr.size, -1, dtype=np.int64)
    for i in prange(n):
        for k in range(offsets[i], offsets[i + 1]):
            j = nbr[k]
            m = mirror[k]
            for kk in range(offsets[j], offsets[j + 1]):
                if nbr[kk] == i and mirror[kk] == m:
                    rev[k] = kk
                    break
    return rev


def reverse_pairs(nl):
    """Index of the reverse pair of every pair; raises if the list is not symmetric."""
    rev = _reverse(nl.offsets, nl.j, nl.mirror)
    if (rev < 0).any():
        raise RuntimeError("neighbour list is not symmetric")
    return rev
