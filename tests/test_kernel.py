"""Kernel normalisation, partition of unity, neighbour search and gradient consistency."""

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.integrate import quad

from sphrc.kernel import kernel, kernel_derivative
from sphrc.neighbours import build_neighbours, mirror_codes
from sphrc.particles import box_lattice
from sphrc.assembly import gradient_weights
from sphrc.particles import Particles


def test_kernel_integrates_to_one():
    # reference: the normalisation 3/(2 pi h^3) makes 4 pi int_0^2h r^2 W dr = 1 exactly;
    # adaptive quadrature is accurate to ~1e-10
    for h in (0.5, 1.0, 2.0):
        val, _ = quad(lambda r: 4 * np.pi * r ** 2 * kernel(np.array([r]), h)[0], 0, 2 * h, points=[h])
        assert_allclose(val, 1.0, rtol=1e-8)


def test_kernel_derivative_matches_finite_difference():
    # reference: central difference of W, error O(eps^2) ~ 1e-9
    h, eps = 1.0, 1e-5
    r = np.linspace(0.05, 1.95, 39)
    fd = (kernel(r + eps, h) - kernel(r - eps, h)) / (2 * eps)
    assert_allclose(kernel_derivative(r, h), fd, atol=1e-8)


def lattice(n=12, dx=0.1, h_ratio=1.2, planes=(np.nan, np.nan, np.nan)):
    X = box_lattice([0, 0, 0], [n * dx] * 3, dx)
    h = h_ratio * dx
    return X, dx, h, build_neighbours(X, h, planes)


def test_partition_of_unity_interior():
    # acceptance: sum_j V_j W_ij = 1 at interior particles within 1e-3 (h = 1.2 dx gives 8.1e-4)
    X, dx, h, nl = lattice()
    interior = np.all((X > 3 * dx) & (X < 9 * dx), axis=1)
    s = np.array([dx ** 3 * (nl.w0[nl.offsets[i]:nl.offsets[i + 1]].sum() + kernel(np.array([0.0]), h)[0])
                  for i in np.nonzero(interior)[0]])
    assert np.abs(s - 1).max() < 1e-3


def test_neighbour_list_matches_brute_force_with_mirrors():
    # reference: all pairs (and their images across the planes x = 0, z = 1.2) within 2h,
    # found by brute force
    planes = (0.0, np.nan, 1.2)
    X, dx, h, nl = lattice(planes=planes)
    codes = mirror_codes(np.array(planes))
    assert codes.tolist() == [0, 1, 4, 5]
    for i in (0, 77, 1000, len(X) - 1):
        expected = set()
        for m in codes:
            img = X.copy()
            if m & 1:
                img[:, 0] = -img[:, 0]
            if m & 4:
                img[:, 2] = 2.4 - img[:, 2]
            r = np.linalg.norm(img - X[i], axis=1)
            expected |= {(j, m) for j in np.nonzero((r < 2 * h) & (r > 1e-12))[0]}
        k = slice(nl.offsets[i], nl.offsets[i + 1])
        assert set(zip(nl.j[k].tolist(), nl.mirror[k].tolist())) == expected


@pytest.mark.parametrize("correction,order", [("linear", 1), ("quadratic", 2)])
def test_gradient_weights_exact_for_polynomials(correction, order):
    # reference: the corrected gradient of a polynomial of degree <= order is exact at every
    # particle, free surfaces and corners included (round-off tolerance 1e-9 relative)
    X, dx, h, nl = lattice(n=8)
    p = Particles(X, np.full(len(X), dx ** 3), np.ones(len(X)), np.zeros(len(X), np.int32), dx)
    G, Gsum, Grev, _ = gradient_weights(p, nl, h, np.zeros(3), correction)
    rng = np.random.default_rng(1)
    a, B = rng.normal(size=3), rng.normal(size=(3, 3))

    def field(Y):
        return Y @ a + (0.5 * np.einsum("ni,ij,nj->n", Y, B + B.T, Y) if order == 2 else 0.0)

    def exact_grad(Y):
        return np.broadcast_to(a, Y.shape) + (Y @ (B + B.T) if order == 2 else 0.0)

    f = field(X)
    i = np.repeat(np.arange(len(X)), np.diff(nl.offsets))
    grad = np.zeros((len(X), 3))
    np.add.at(grad, i, (f[nl.j] - f[i])[:, None] * G)
    assert_allclose(grad, exact_grad(X), atol=1e-9 * np.abs(exact_grad(X)).max())
    # the reverse weight of pair (i, j) is the weight of pair (j, i)
    for k in range(nl.offsets[0], nl.offsets[1]):
        j = nl.j[k]
        kk = nl.offsets[j] + np.nonzero(nl.j[nl.offsets[j]:nl.offsets[j + 1]] == 0)[0][0]
        assert_allclose(Grev[k], G[kk])
