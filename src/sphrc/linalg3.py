"""Small 3x3 helpers for the jitted kernels (no allocation, no Python objects)."""

import numpy as np

from .jit import kernel


@kernel(inline="always")
def _det(a):
    return (a[0, 0] * (a[1, 1] * a[2, 2] - a[1, 2] * a[2, 1])
            - a[0, 1] * (a[1, 0] * a[2, 2] - a[1, 2] * a[2, 0])
            + a[0, 2] * (a[1, 0] * a[2, 1] - a[1, 1] * a[2, 0]))


@kernel(inline="always")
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


@kernel(inline="always")
def _matmul(a, b, out):
    for i in range(3):
        for j in range(3):
            out[i, j] = a[i, 0] * b[0, j] + a[i, 1] * b[1, j] + a[i, 2] * b[2, j]


@kernel(inline="always")
def _sym_eigvals(a):
    """Eigenvalues (descending) of a symmetric 3x3 matrix, trigonometric closed form
    (Smith 1961, Commun. ACM 4(4):168)."""
    p1 = a[0, 1] ** 2 + a[0, 2] ** 2 + a[1, 2] ** 2
    q = (a[0, 0] + a[1, 1] + a[2, 2]) / 3.0
    if p1 == 0.0:
        e0, e1, e2 = a[0, 0], a[1, 1], a[2, 2]
        hi = max(e0, max(e1, e2))
        lo = min(e0, min(e1, e2))
        return hi, e0 + e1 + e2 - hi - lo, lo
    p2 = (a[0, 0] - q) ** 2 + (a[1, 1] - q) ** 2 + (a[2, 2] - q) ** 2 + 2.0 * p1
    p = (p2 / 6.0) ** 0.5
    b00, b11, b22 = (a[0, 0] - q) / p, (a[1, 1] - q) / p, (a[2, 2] - q) / p
    b01, b02, b12 = a[0, 1] / p, a[0, 2] / p, a[1, 2] / p
    r = 0.5 * (b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02))
    r = min(max(r, -1.0), 1.0)  # round-off guard: the exact value lies in [-1, 1]
    phi = np.arccos(r) / 3.0
    e0 = q + 2.0 * p * np.cos(phi)
    e2 = q + 2.0 * p * np.cos(phi + 2.0 * np.pi / 3.0)
    return e0, 3.0 * q - e0 - e2, e2


@kernel()
def _sym_eig(a, vals, vecs):
    """Eigen-decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations
    (_align_principal from the identity).

    vals (3,) in descending order; the rows of vecs (3, 3) are the unit eigenvectors."""
    m = a.copy()
    frame = np.eye(3)
    _align_principal(m, frame)
    order = np.argsort(np.array([-m[0, 0], -m[1, 1], -m[2, 2]]))
    for r in range(3):
        vals[r] = m[order[r], order[r]]
        for k in range(3):
            vecs[r, k] = frame[order[r], k]


@kernel()
def _align_principal(m, frame):
    """Diagonalise the symmetric m in place by cyclic Jacobi rotations, m <- J^T m J, with the
    rows of ``frame`` carried along (frame <- J^T frame, so m stays frame T frame^T of the same
    T). The rows are not reordered: from a nearly diagonal m (last step's principal frame)
    each row turns by the smallest angle, so it follows its eigenvector continuously, and one
    sweep usually suffices. No allocation."""
    for _ in range(50):
        off = m[0, 1] ** 2 + m[0, 2] ** 2 + m[1, 2] ** 2
        if off <= 1e-30 * (m[0, 0] ** 2 + m[1, 1] ** 2 + m[2, 2] ** 2) or off == 0.0:
            break
        for k in range(3):
            p, q = (0, 1) if k == 0 else ((0, 2) if k == 1 else (1, 2))
            if m[p, q] == 0.0:
                continue
            theta = 0.5 * (m[q, q] - m[p, p]) / m[p, q]
            t = (1.0 if theta >= 0 else -1.0) / (abs(theta) + np.sqrt(theta * theta + 1.0))
            c = 1.0 / np.sqrt(t * t + 1.0)
            s = t * c
            for r in range(3):
                mrp, mrq = m[r, p], m[r, q]
                m[r, p] = c * mrp - s * mrq
                m[r, q] = s * mrp + c * mrq
            for r in range(3):
                mpr, mqr = m[p, r], m[q, r]
                m[p, r] = c * mpr - s * mqr
                m[q, r] = s * mpr + c * mqr
                fp, fq = frame[p, r], frame[q, r]
                frame[p, r] = c * fp - s * fq
                frame[q, r] = s * fp + c * fq


@kernel(inline="always")
def _hughes_winget(Wsp, dt, Q):
    """Q = (I - S)^-1 (I + S), S = dt/2 W: the orthogonal incremental rotation of the Jaumann
    rate (Hughes & Winget 1980), exact for invariants under any spin. Closed form of this
    Cayley transform for a skew S with axial vector s: Q = I + 2 (S + S S) / (1 + s.s)."""
    h = 0.5 * dt
    s0 = h * Wsp[2, 1]
    s1 = h * Wsp[0, 2]
    s2 = h * Wsp[1, 0]
    f = 2.0 / (1.0 + s0 * s0 + s1 * s1 + s2 * s2)
    for a in range(3):
        for b in range(3):
            ss = 0.0
            for c in range(3):
                ss += h * h * Wsp[a, c] * Wsp[c, b]
            Q[a, b] = (1.0 if a == b else 0.0) + f * (h * Wsp[a, b] + ss)


@kernel(inline="always")
def _rotate(T, Q, out):
    """out = Q T Q^T."""
    for a in range(3):
        for b in range(3):
            s = 0.0
            for c in range(3):
                for e in range(3):
                    s += Q[a, c] * T[c, e] * Q[b, e]
            out[a, b] = s


@kernel(inline="always")
def _contract(a, b):
    """a : b of two 3x3 matrices."""
    s = 0.0
    for i in range(3):
        for j in range(3):
            s += a[i, j] * b[i, j]
    return s
