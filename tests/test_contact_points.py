"""Face contact points (contact_points.py): tiling, interpolation and its transpose (the Hertz
impact with face contact is in test_hertz.py)."""

import numpy as np
from numpy.testing import assert_allclose

from sphrc.contact_points import _interpolate, _spread, lattice_faces
from sphrc.particles import box_lattice

LOWER, UPPER, DX = np.array([0.0, 0.0, -0.03]), np.array([0.05, 0.04, 0.0]), 0.01
COUNTS = np.rint((UPPER - LOWER) / DX).astype(int)
PLANES = np.array([0.0, 0.0, np.nan])  # a quarter model: symmetry on x = 0 and y = 0


def faces(per_spacing=3):
    return lattice_faces(LOWER, COUNTS, np.full(3, DX), PLANES, per_spacing)


def test_points_tile_the_free_faces():
    # the points' areas add up to each face not on a symmetry plane, exactly (round-off)
    X, index, weight, sign, area = faces()
    size = UPPER - LOWER
    free = {("x", 1): size[1] * size[2], ("y", 1): size[0] * size[2],
            ("z", 0): size[0] * size[1], ("z", 1): size[0] * size[1]}
    for (axis, side), expected in free.items():
        k = "xyz".index(axis)
        on = np.isclose(X[:, k], (LOWER, UPPER)[side][k])
        assert_allclose(area[on].sum(), expected, rtol=1e-12)
    assert_allclose(area.sum(), sum(free.values()), rtol=1e-12)  # and nothing on x = 0 or y = 0
    assert_allclose(weight.sum(axis=1), 1.0, rtol=1e-12)  # a partition of unity


def test_interpolation_reproduces_symmetric_linear_fields():
    # reference: a displacement u = (a x, b y, c z + e), linear and mirror-symmetric about
    # x = 0 and y = 0, is reproduced exactly (1e-15 m) wherever a point lies between particle
    # centres or between a particle and its mirror image; beyond the outermost centre at a
    # free edge the point takes that particle's displacement (the clamped coordinate)
    X, index, weight, sign, area = faces()
    P = box_lattice(LOWER, UPPER, DX)
    gradient, e = np.array([1e-3, -2e-3, 3e-3]), np.array([0.0, 0.0, -1e-4])
    u, v = P * gradient + e, np.zeros_like(P)
    xq, vq = np.empty_like(X), np.empty_like(X)
    _interpolate(X, u, v, index, weight, sign, xq, vq)
    # mirrored, not clamped, at the symmetry planes x = 0 and y = 0 (the lower faces)
    clamped = np.clip(X, np.append(LOWER[:2], LOWER[2] + DX / 2), UPPER - DX / 2)
    assert_allclose(xq - X, clamped * gradient + e, rtol=0, atol=1e-15)


def test_spreading_is_the_transpose_of_interpolation():
    # the force on the particles, f_k = sum_q N_k S_k f_q, does the same power as the point
    # forces at the interpolated velocities: sum_q f_q . v_q = sum_k f_k . v_k (round-off);
    # this is what keeps the contact work in the energy balance exact
    rng = np.random.default_rng(1)
    X, index, weight, sign, area = faces()
    n = int(np.prod(COUNTS))
    u, v = rng.normal(size=(n, 3)), rng.normal(size=(n, 3))
    fq, f = rng.normal(size=X.shape), np.zeros((n, 3))
    xq, vq = np.empty_like(X), np.empty_like(X)
    _interpolate(X, u, v, index, weight, sign, xq, vq)
    _spread(fq, index, weight, sign, f)
    assert_allclose((fq * vq).sum(), (f * v).sum(), rtol=1e-12)
    assert_allclose(f[:, 2].sum(), fq[:, 2].sum(), rtol=1e-12)  # z never flips: no mirror in z
