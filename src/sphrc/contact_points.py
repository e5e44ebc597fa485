"""Where the rigid bodies touch the body: its contact points (``solver.contact_surface``).

- ``particles``: every particle is a sphere of radius r_p = dx / 2 with the penalty stiffness
  k_i = kappa E_i dx, a contact pressure kappa E d / dx on its face area dx^2 at penetration d.
  A rigid sphere of radius R on a flat face then meets the bumps of the particle spheres: the
  first ring of particles carries the whole load until the tip has sunk some dx^2 / (2 R) into
  it (7 mm for R = 90 mm at dx = 25 mm).
- ``faces``: quadrature points on the lattice's faces (not those on a symmetry plane), n_q per
  spacing along each face direction (``solver.contact_points_per_spacing``), each of area
  A_q = s_1 s_2 / n_q^2 and stiffness k_q = kappa E A_q / dx: the same pressure law on the
  flat face. A point's position and velocity interpolate the face layer of particles
  bilinearly, x_q = X_q + sum_k N_k S_k u_k (N_k the bilinear weights, constant beyond the
  outermost particle centre at a free edge; S_k the sign flips of a mirror image across a
  symmetry plane), and its force goes back with the same weights, f_k += N_k S_k f_q. The
  force is the gradient of one penalty potential, so the contact stays conservative, and a
  striker's load spreads over the patch it touches.
"""

import numpy as np
from numba import prange

from .jit import kernel


class ParticleContact:
    """The particles as contact spheres of radius dx / 2."""

    def __init__(self, X, E, spacing, kappa):
        self.X, self.radius = X, 0.5 * spacing
        self.stiffness = kappa * E * spacing

    def points(self, particles):
        """Positions, velocities and the force array of the contact points."""
        return particles.x, particles.v, particles.f_contact

    def finish(self, particles):
        """Nothing to hand back: the points are the particles."""


class FaceContact:
    """Quadrature points on lattice faces, bilinearly tied to the face layer of particles."""

    def __init__(self, X, index, weight, sign, area, E, spacing, kappa):
        self.X, self.index, self.weight, self.sign = X, index, weight, sign
        self.radius = 0.0
        self.stiffness = kappa * area / spacing * (weight * E[index]).sum(axis=1)
        self.x, self.v, self.f = X.copy(), np.zeros_like(X), np.zeros_like(X)

    def points(self, particles):
        p = particles
        _interpolate(self.X, p.u, p.v, self.index, self.weight, self.sign, self.x, self.v)
        self.f[:] = 0.0
        return self.x, self.v, self.f

    def finish(self, particles):
        """Spread the points' forces onto the particles (the transpose of the interpolation)."""
        _spread(self.f, self.index, self.weight, self.sign, particles.f_contact)


@kernel(parallel=True)
def _interpolate(Xq, u, v, index, weight, sign, xq, vq):
    """x_q = X_q + sum_k N_k S_k u_k and v_q = sum_k N_k S_k v_k."""
    for q in prange(Xq.shape[0]):
        for c in range(3):
            du = 0.0
            dv = 0.0
            for k in range(index.shape[1]):
                j = index[q, k]
                s = weight[q, k] * sign[q, k, c]
                du += s * u[j, c]
                dv += s * v[j, c]
            xq[q, c] = Xq[q, c] + du
            vq[q, c] = dv


@kernel()
def _spread(fq, index, weight, sign, f):
    """f_k += N_k S_k f_q (serial: points share particles)."""
    for q in range(fq.shape[0]):
        if fq[q, 0] == 0.0 and fq[q, 1] == 0.0 and fq[q, 2] == 0.0:
            continue
        for k in range(index.shape[1]):
            j = index[q, k]
            for c in range(3):
                f[j, c] += weight[q, k] * sign[q, k, c] * fq[q, c]


def _axis_weights(xi, lower, step, count, mirror_lower, mirror_upper):
    """Linear interpolation along one lattice axis between cell centres lower + (i + 1/2) step:
    (i, weight, mirrored) for the two neighbours of each coordinate ``xi``. Beyond the first
    (last) centre the outer neighbour is the mirror image of that particle if a symmetry plane
    lies on that face, else the weight stays on the particle."""
    t = (xi - lower) / step - 0.5
    i0 = np.floor(t).astype(int)
    frac = t - i0
    lo, hi = np.clip(i0, 0, count - 1), np.clip(i0 + 1, 0, count - 1)
    w_lo, w_hi = 1.0 - frac, frac.copy()
    below, above = i0 < 0, i0 >= count - 1  # a mirror image sits one step beyond the face's particle
    if not mirror_lower:
        w_lo[below], w_hi[below] = 0.0, 1.0
    if not mirror_upper:
        w_lo[above], w_hi[above] = 1.0, 0.0
    return (lo, w_lo, below & bool(mirror_lower)), (hi, w_hi, above & bool(mirror_upper))


def lattice_faces(lower, counts, steps, planes, per_spacing):
    """Contact quadrature points of the faces of a cell-centred lattice (particle index
    (i n_y + j) n_z + k, as ``particles.box_lattice`` and ``specimen.fitted_lattice`` order
    them) that do not lie on a symmetry plane (``planes``: coordinate per axis, NaN none).
    Returns X (Q, 3), index (Q, 4), weight (Q, 4), sign (Q, 4, 3) and area (Q,)."""
    lower, counts, steps = np.asarray(lower, float), np.asarray(counts, int), np.asarray(steps, float)
    upper = lower + counts * steps
    on_plane = [[bool(np.isfinite(planes[a]) and abs(planes[a] - face) < 1e-9 * steps[a])
                 for face in (lower[a], upper[a])] for a in range(3)]
    out = [[] for _ in range(5)]
    for a in range(3):
        b, c = [k for k in range(3) if k != a]
        qb = lower[b] + (np.arange(counts[b] * per_spacing) + 0.5) * steps[b] / per_spacing
        qc = lower[c] + (np.arange(counts[c] * per_spacing) + 0.5) * steps[c] / per_spacing
        gb, gc = (g.ravel() for g in np.meshgrid(qb, qc, indexing="ij"))
        wb = _axis_weights(gb, lower[b], steps[b], counts[b], *on_plane[b])
        wc = _axis_weights(gc, lower[c], steps[c], counts[c], *on_plane[c])
        for side, layer, coordinate in ((0, 0, lower[a]), (1, counts[a] - 1, upper[a])):
            if on_plane[a][side]:
                continue
            X = np.empty((len(gb), 3))
            X[:, a], X[:, b], X[:, c] = coordinate, gb, gc
            index, weight, sign = [], [], []
            for ib, w1, m1 in wb:
                for ic, w2, m2 in wc:
                    ijk = np.empty((len(gb), 3), int)
                    ijk[:, a], ijk[:, b], ijk[:, c] = layer, ib, ic
                    index.append((ijk[:, 0] * counts[1] + ijk[:, 1]) * counts[2] + ijk[:, 2])
                    weight.append(w1 * w2)
                    s = np.ones((len(gb), 3))
                    s[m1, b] = -1.0
                    s[m2, c] = -1.0
                    sign.append(s)
            out[0].append(X)
            out[1].append(np.stack(index, axis=1))
            out[2].append(np.stack(weight, axis=1))
            out[3].append(np.stack(sign, axis=1))
            out[4].append(np.full(len(gb), steps[b] * steps[c] / per_spacing ** 2))
    return tuple(np.concatenate(parts) for parts in out)


def contact_points(solver, particles, E, lattice, planes):
    """The contact points the solver section asks for; ``lattice`` = (lower, counts, steps) of
    the particles' leading cell-centred lattice (needed by ``faces``)."""
    kappa, dx = solver["contact_stiffness"], particles.spacing
    if solver["contact_surface"] == "particles":
        return ParticleContact(particles.X, E, dx, kappa)
    X, index, weight, sign, area = lattice_faces(*lattice, planes, solver["contact_points_per_spacing"])
    return FaceContact(X, index, weight, sign, area, E, dx, kappa)
