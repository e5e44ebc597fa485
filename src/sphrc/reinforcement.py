"""Reinforcement as 1-D members: truss elements along each bar, bonded to the concrete.

A bar (or stirrup) is a chain of nodes on its design axis. The nodes are particles of the run
(mass rho_s A ds) but not of the SPH continuum: they have no SPH neighbours, so the steel does
not resist crack opening across the bar, and its strain is the axial strain along the bar.

Truss element e between nodes a and b (b may be the mirror image of a across a symmetry plane):

    eps = l / L0 - 1,   sigma = E (eps - eps_p),   N = A sigma,   f_a = +N e_ab,  f_b = -N e_ab

with uniaxial von Mises plasticity (yield f_y SDIF + H eps_p_eq, radial return), fracture at
eps_p_eq > eps_f (N = 0 afterwards) and the Malvar-Crawford SDIF at the element's axial rate;
a bar of an ``elastic`` material (verification runs) stays elastic.

Bond (``bond.py``): each node n is tied to the concrete displacement interpolated at its
reference position by linear moving least squares, u_c(n) = sum_k phi_nk u_k (exact for linear
fields). The relative displacement delta = u_n - u_c splits into the slip s = delta . t along
the bar and the transverse part; the axial bond force is tau(s) pi d ds, the transverse one a
linear spring. The reaction goes back to the concrete with the same weights phi_nk, so
momentum is conserved and the bond work is recorded.
"""

from dataclasses import dataclass

import numpy as np

from .jit import kernel
from .bond import BP_KPERP, _bond_tau, bond_parameters
from .dif import _sdif
from .neighbours import _reflect, _sign
from .state import P_E, P_EPS_F, P_FY, P_SRATE, STEEL
from .steel import _flow_stress, _plastic_increment

# element state columns
E_EPSP, E_EQPS, E_FAILED, E_SIGMA, E_LENGTH, E_WP, E_RATE = range(7)
NESTATE = 7
# node (bond) state columns: largest |slip|, bond stress, slip, relative displacement (3),
# bond force on the node (3)
B_SMAX, B_TAU, B_SLIP, B_DELTA, B_FORCE = 0, 1, 2, 3, 6
NBSTATE = 9


@dataclass
class Members:
    """The reinforcement of a run: nodes, truss elements and bond stencils."""

    node: np.ndarray  # (nn,) particle index of each node
    tangent: np.ndarray  # (nn, 3) unit bar axis at each node (reference configuration)
    perimeter_length: np.ndarray  # (nn,) pi d ds: the bond area of each node, m^2
    transverse_stiffness: np.ndarray  # (nn,) transverse bond spring of each node, N/m
    elem_a: np.ndarray  # (ne,) particle index of the first node
    elem_b: np.ndarray  # (ne,) particle index of the second node (a itself for a mirror element)
    elem_mirror: np.ndarray  # (ne,) reflection mask of node b (0: b itself)
    elem_area: np.ndarray  # (ne,) cross-sectional area, m^2
    elem_length: np.ndarray  # (ne,) reference length L0, m
    elem_material: np.ndarray  # (ne,) material row
    elem_line: np.ndarray  # (ne,) reinforcement line (bar or stirrup) of the element
    bond_offsets: np.ndarray  # (nn + 1,) stencil of node n is bond_offsets[n]:bond_offsets[n+1]
    bond_j: np.ndarray  # concrete particle of each stencil entry
    bond_mirror: np.ndarray  # its reflection mask
    bond_phi: np.ndarray  # its interpolation weight
    bond_params: np.ndarray  # (nn, NBPARAM) bond law parameters of each node (bond.bond_parameters)
    elem_state: np.ndarray = None  # (ne, NESTATE)
    bond_state: np.ndarray = None  # (nn, NBSTATE)

    def __post_init__(self):
        if self.elem_state is None:
            self.elem_state = np.zeros((self.elem_a.size, NESTATE))
            self.elem_state[:, E_LENGTH] = self.elem_length
        if self.bond_state is None:
            self.bond_state = np.zeros((self.node.size, NBSTATE))

    @property
    def n_elements(self):
        return self.elem_a.size

    def axial_strain(self):
        """Axial strain l / L0 - 1 of every element (from the stored current length)."""
        return self.elem_state[:, E_LENGTH] / self.elem_length - 1.0

    def axial_force(self):
        return self.elem_state[:, E_SIGMA] * self.elem_area

    def plastic_work(self):
        """Plastic work of the modelled part of the reinforcement, J."""
        return float(self.elem_state[:, E_WP].sum())

    def node_values(self, values, n, reduce=np.maximum):
        """Element ``values`` carried to the (n) particles: for each node the ``reduce`` over
        its elements, NaN elsewhere."""
        out = np.full(n, np.nan)
        for idx in (self.elem_a, self.elem_b):
            cur = out[idx]
            out[idx] = np.where(np.isnan(cur), values, reduce(cur, values))
        return out

    def zigzag(self):
        """Largest difference of axial strain between neighbouring elements of one line."""
        eps = self.axial_strain()
        same = self.elem_line[1:] == self.elem_line[:-1]
        return float(np.abs(np.diff(eps))[same].max()) if same.any() else 0.0


def build_members(X, lines, h, planes, mls_stencil, bond, concrete):
    """Members from reinforcement ``lines``: dicts with ``nodes`` (particle indices in order
    along the line), ``direction`` (unit vector along it), ``area``, ``diameter``,
    ``segment_length``, ``material`` (row), ``closed_to`` (index of a
    line whose first node follows this line's last node, or None) and ``mirror_start`` /
    ``mirror_end`` (reflection mask of the image beyond the first / last node, 0: none).

    ``mls_stencil(i)`` gives the concrete neighbours of particle i as (j, mirror, w) arrays;
    ``bond`` is the validated bond dict, ``concrete`` the validated concrete material."""
    planes = np.nan_to_num(np.asarray(planes, float))
    a, b, mir, area, length, mat, line_of = [], [], [], [], [], [], []
    nodes, tangents, perim, kperp, bparams = [], [], [], [], []

    def image(i, m):
        return np.array([_reflect(X[i], m, planes, k) for k in range(3)])

    def element(i, j, m, ln, seg):
        xj = image(j, m) if m else X[j]
        a.append(i)
        b.append(j)
        mir.append(m)
        area.append(ln["area"])
        length.append(float(np.linalg.norm(xj - X[i])))
        mat.append(ln["material"])
        line_of.append(seg)

    for seg, ln in enumerate(lines):
        idx = list(ln["nodes"])
        if ln.get("mirror_start"):
            element(idx[0], idx[0], ln["mirror_start"], ln, seg)
        for i, j in zip(idx[:-1], idx[1:]):
            element(i, j, 0, ln, seg)
        if ln.get("closed_to") is not None:
            element(idx[-1], lines[ln["closed_to"]]["nodes"][0], 0, ln, seg)
        if ln.get("mirror_end"):
            element(idx[-1], idx[-1], ln["mirror_end"], ln, seg)
        t = np.asarray(ln["direction"], float)
        ds = ln["segment_length"]
        row = bond_parameters(bond, concrete, ln["diameter"])
        for i in idx:
            nodes.append(i)
            tangents.append(t)
            perim.append(np.pi * ln["diameter"] * ds)
            kperp.append(row[BP_KPERP] * concrete["youngs_modulus"] * ds)
            bparams.append(row)
    nodes = np.array(nodes, dtype=np.int64)
    offsets = [0]
    js, ms, phis = [], [], []
    for i in nodes:
        j, m, w = mls_stencil(i)
        phi = _mls_weights(X, i, j, m, w, planes, h)
        js.append(j)
        ms.append(m)
        phis.append(phi)
        offsets.append(offsets[-1] + len(j))
    cat = (lambda parts, dt: np.concatenate(parts).astype(dt) if parts else np.zeros(0, dt))
    return Members(nodes, np.array(tangents).reshape(-1, 3), np.array(perim), np.array(kperp),
                   np.array(a, dtype=np.int64), np.array(b, dtype=np.int64),
                   np.array(mir, dtype=np.int64), np.array(area), np.array(length),
                   np.array(mat, dtype=np.int64), np.array(line_of, dtype=np.int64),
                   np.array(offsets, dtype=np.int64), cat(js, np.int64), cat(ms, np.int64),
                   cat(phis, np.float64), np.array(bparams).reshape(len(nodes), -1))


def _mls_weights(X, i, j, m, w, planes, h):
    """Linear moving-least-squares weights at X_i from the points X_j (images by mask m)."""
    if len(j) < 4:
        raise ValueError(f"reinforcement node {i} at {X[i].tolist()} has {len(j)} concrete "
                         "neighbours: too few to interpolate the concrete displacement")
    d = np.array([[_reflect(X[jj], mm, planes, k) for k in range(3)] for jj, mm in zip(j, m)]) - X[i]
    P = np.column_stack([np.ones(len(j)), d / h])
    M = (P * w[:, None]).T @ P
    c = np.linalg.solve(M, np.array([1.0, 0.0, 0.0, 0.0]))
    return w * (P @ c)


@kernel()
def _truss_forces(x, v, elem_a, elem_b, elem_mirror, planes, area, L0, elem_material, models, params,
                  elem_state, dt, f_out, e_int):
    """Axial forces of all truss elements added to f_out; stress work added to e_int.
    ``models`` holds the material model codes: an element of an elastic material (verification
    runs) stays elastic, one of steel yields, hardens and breaks.

    With dt = 0 the forces of the current state are evaluated without updating it."""
    for e in range(elem_a.size):
        a = elem_a[e]
        b = elem_b[e]
        m = elem_mirror[e]
        d0 = _reflect(x[b], m, planes, 0) - x[a, 0]
        d1 = _reflect(x[b], m, planes, 1) - x[a, 1]
        d2 = _reflect(x[b], m, planes, 2) - x[a, 2]
        ln = np.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
        e0, e1, e2 = d0 / ln, d1 / ln, d2 / ln
        st = elem_state[e]
        prm = params[elem_material[e]]
        if dt > 0.0:
            dv = (_sign(m, 0) * v[b, 0] - v[a, 0]) * e0 + (_sign(m, 1) * v[b, 1] - v[a, 1]) * e1 \
                + (_sign(m, 2) * v[b, 2] - v[a, 2]) * e2
            rate = abs(dv) / L0[e]
            st[E_RATE] = rate
            n_old = st[E_SIGMA] * area[e]
            if st[E_FAILED] > 0.0:
                sig = 0.0
            else:
                E = prm[P_E]
                eps = ln / L0[e] - 1.0
                sdif = _sdif(rate, prm[P_FY]) if prm[P_SRATE] > 0 else 1.0
                sig = E * (eps - st[E_EPSP])
                if models[elem_material[e]] == STEEL and abs(sig) > _flow_stress(prm, st[E_EQPS], sdif):
                    dg = _plastic_increment(prm, st[E_EQPS], abs(sig), E, sdif)
                    sgn = 1.0 if sig > 0.0 else -1.0
                    st[E_EPSP] += sgn * dg
                    st[E_EQPS] += dg
                    sig -= sgn * E * dg
                    share = 0.5 if m != 0 else 1.0
                    st[E_WP] += share * abs(sig) * dg * area[e] * L0[e]
                    if st[E_EQPS] > prm[P_EPS_F]:
                        st[E_FAILED] = 1.0
                        sig = 0.0
            # stress work of the modelled part (half an element across a symmetry plane)
            w = 0.5 * (n_old + sig * area[e]) * (ln - st[E_LENGTH])
            if m != 0:
                e_int[a] += 0.5 * w
            else:
                e_int[a] += 0.5 * w
                e_int[b] += 0.5 * w
            st[E_SIGMA] = sig
            st[E_LENGTH] = ln
        N = st[E_SIGMA] * area[e]
        f_out[a, 0] += N * e0
        f_out[a, 1] += N * e1
        f_out[a, 2] += N * e2
        if m == 0:
            f_out[b, 0] -= N * e0
            f_out[b, 1] -= N * e1
            f_out[b, 2] -= N * e2


@kernel()
def _bond_forces(u, node, tangent, perim, kperp, offsets, bj, bm, phi, bparams, bstate, update, f_out):
    """Bond forces between every node and the concrete, added to f_out; returns the work
    increment of the bond forces on the particles (trapezoidal, 0 when not ``update``)."""
    work = 0.0
    for n in range(node.size):
        i = node[n]
        uc0 = uc1 = uc2 = 0.0
        for k in range(offsets[n], offsets[n + 1]):
            j = bj[k]
            m = bm[k]
            uc0 += phi[k] * _sign(m, 0) * u[j, 0]
            uc1 += phi[k] * _sign(m, 1) * u[j, 1]
            uc2 += phi[k] * _sign(m, 2) * u[j, 2]
        r0, r1, r2 = u[i, 0] - uc0, u[i, 1] - uc1, u[i, 2] - uc2
        t0, t1, t2 = tangent[n, 0], tangent[n, 1], tangent[n, 2]
        s = r0 * t0 + r1 * t1 + r2 * t2
        st = bstate[n]
        if update:
            tau = _bond_tau(s, st, bparams[n])
        else:
            tau = st[B_TAU]
        fa = tau * perim[n]
        # force on the node: - (axial bond force along t + transverse spring)
        g0 = -(fa * t0 + kperp[n] * (r0 - s * t0))
        g1 = -(fa * t1 + kperp[n] * (r1 - s * t1))
        g2 = -(fa * t2 + kperp[n] * (r2 - s * t2))
        if update:
            # work of the bond forces on the particles: f_node . d(u_n - u_c)
            work += 0.5 * ((st[B_FORCE] + g0) * (r0 - st[B_DELTA]) + (st[B_FORCE + 1] + g1) * (r1 - st[B_DELTA + 1])
                           + (st[B_FORCE + 2] + g2) * (r2 - st[B_DELTA + 2]))
            st[B_TAU] = tau
            st[B_SLIP] = s
            st[B_DELTA], st[B_DELTA + 1], st[B_DELTA + 2] = r0, r1, r2
            st[B_FORCE], st[B_FORCE + 1], st[B_FORCE + 2] = g0, g1, g2
        f_out[i, 0] += g0
        f_out[i, 1] += g1
        f_out[i, 2] += g2
        for k in range(offsets[n], offsets[n + 1]):
            j = bj[k]
            m = bm[k]
            f_out[j, 0] -= phi[k] * _sign(m, 0) * g0
            f_out[j, 1] -= phi[k] * _sign(m, 1) * g1
            f_out[j, 2] -= phi[k] * _sign(m, 2) * g2
    return work
