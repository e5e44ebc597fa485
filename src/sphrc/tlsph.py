"""Total-Lagrangian SPH kernels (the local physics steps of one time step).

Reading of the paper's eqs. (5)-(7) in the reference configuration (Vignjevic et al. 2006;
Ganzenmueller 2015). Every gradient is a fixed linear combination of neighbour differences,

    F_i     = sum_j (x_j - x_i) (x) G_ij                   (deformation gradient)
    dF_i/dt = sum_j (v_j - v_i) (x) G_ij,   L_i = dF_i/dt F_i^-1        (eqs. 6-7)

with weights G_ij computed once in the reference configuration, either

* ``linear``:    G_ij = V_j B_i^-T grad W_ij, B_i = sum_j V_j (X_j - X_i) (x) grad W_ij
                 (Bonet & Lok 1999; exact for linear fields), or
* ``quadratic``: G_ij = V_j W_ij [M_i^-1 P_ij]_(1..3), the gradient of a kernel-weighted
                 least-squares fit with the basis P = (dX, dX dX) (exact for quadratic fields,
                 i.e. for bending, also at free surfaces).

The momentum equation (eq. 5) is the variational one belonging to that F, which conserves
momentum and energy for any weights:

    m_i dv_i/dt = V_i P_i sum_j G_ij - sum_j V_j P_j G_ji + f_hg + f_av,   P = J sigma F^-T,

and density is rho0 / det F. Kernels never see current particle distances, so there is no
tensile instability. Zero-energy modes are suppressed by Ganzenmueller's (2015) hourglass
force built on the symmetric error (F_i + F_j)/2 X_ij - x_ij, which vanishes for any
quadratic displacement field, and shocks by Monaghan's artificial viscosity evaluated in the
current configuration.
"""

from collections import namedtuple

import numpy as np
from numba import prange

from .jit import kernel
from .kernel import _dwdr
from .linalg3 import _inv, _matmul, _sym_eigvals
from .materials import WORK_MATRICES, _update_stress
from .neighbours import _reflect, _sign
from .state import S_DAMAGE

Pairs = namedtuple("Pairs", "offsets nbr mirror planes dX hg_weight reverse G Grev")
Pairs.__doc__ = """The fixed pair relations the per-step kernels loop over: compressed rows (offsets,
neighbour index, reflection mask) with the symmetry-plane coordinates the masks reflect
across, and per pair the reference separation R(X_j) - X_i, the hourglass weight W / |dX|^2,
the index of the reverse pair and the gradient weights G_ij and G_ji."""


@kernel(inline="always")
def _solve(M, b, nrow):
    """Solve M y = b in place by Gaussian elimination with partial pivoting (M, b destroyed).

    Returns the smallest pivot relative to the largest diagonal entry (0: singular)."""
    scale = 0.0
    for r in range(nrow):
        scale = max(scale, abs(M[r, r]))
    smallest = np.inf
    for c in range(nrow):
        p = c
        for r in range(c + 1, nrow):
            if abs(M[r, c]) > abs(M[p, c]):
                p = r
        if p != c:
            for q in range(nrow):
                M[c, q], M[p, q] = M[p, q], M[c, q]
            for q in range(b.shape[1]):
                b[c, q], b[p, q] = b[p, q], b[c, q]
        piv = M[c, c]
        smallest = min(smallest, abs(piv) / scale)
        if piv == 0.0:
            return 0.0
        for r in range(c + 1, nrow):
            f = M[r, c] / piv
            for q in range(c, nrow):
                M[r, q] -= f * M[c, q]
            for q in range(b.shape[1]):
                b[r, q] -= f * b[c, q]
    for c in range(nrow - 1, -1, -1):
        for q in range(b.shape[1]):
            s = b[c, q]
            for r in range(c + 1, nrow):
                s -= M[c, r] * b[r, q]
            b[c, q] = s / M[c, c]
    return smallest


@kernel(parallel=True)
def _gradient_weights(X, vol, offsets, nbr, mirror, w0, grad0, planes, h, quadratic, G, Gsum):
    """Per-pair gradient weights G (see module docstring) and Gsum_i = sum_j G_ij.

    Returns an array flagging particles whose quadratic fit was singular and fell back to the
    linear correction (2) or whose linear correction was singular too (1)."""
    n = X.shape[0]
    status = np.zeros(n, dtype=np.int64)
    for i in prange(n):
        lo = offsets[i]
        hi = offsets[i + 1]
        done = False
        if quadratic:
            M = np.zeros((9, 9))
            P = np.empty(9)
            # moments of the scaled basis; the right-hand side is solved for the first 3 rows
            for k in range(lo, hi):
                d0 = (_reflect(X[nbr[k]], mirror[k], planes, 0) - X[i, 0]) / h
                d1 = (_reflect(X[nbr[k]], mirror[k], planes, 1) - X[i, 1]) / h
                d2 = (_reflect(X[nbr[k]], mirror[k], planes, 2) - X[i, 2]) / h
                P[0], P[1], P[2] = d0, d1, d2
                P[3], P[4], P[5] = d0 * d0, d1 * d1, d2 * d2
                P[6], P[7], P[8] = d0 * d1, d0 * d2, d1 * d2
                w = vol[nbr[k]] * w0[k]
                for a in range(9):
                    for b in range(9):
                        M[a, b] += w * P[a] * P[b]
            # C = M^-1 restricted to rows 0..2: solve M C^T = E (first three unit vectors)
            E = np.zeros((9, 3))
            E[0, 0] = 1.0
            E[1, 1] = 1.0
            E[2, 2] = 1.0
            if _solve(M, E, 9) > 1e-10:
                sx = sy = sz = 0.0
                for k in range(lo, hi):
                    d0 = (_reflect(X[nbr[k]], mirror[k], planes, 0) - X[i, 0]) / h
                    d1 = (_reflect(X[nbr[k]], mirror[k], planes, 1) - X[i, 1]) / h
                    d2 = (_reflect(X[nbr[k]], mirror[k], planes, 2) - X[i, 2]) / h
                    P[0], P[1], P[2] = d0, d1, d2
                    P[3], P[4], P[5] = d0 * d0, d1 * d1, d2 * d2
                    P[6], P[7], P[8] = d0 * d1, d0 * d2, d1 * d2
                    w = vol[nbr[k]] * w0[k] / h
                    for a in range(3):
                        s = 0.0
                        for b in range(9):
                            s += E[b, a] * P[b]  # M^-1 symmetric: row a of M^-1 is column a
                        G[k, a] = w * s
                    sx += G[k, 0]
                    sy += G[k, 1]
                    sz += G[k, 2]
                Gsum[i, 0], Gsum[i, 1], Gsum[i, 2] = sx, sy, sz
                done = True
            else:
                status[i] = 2
        if not done:
            B = np.zeros((3, 3))
            Binv = np.empty((3, 3))
            for k in range(lo, hi):
                for a in range(3):
                    d = _reflect(X[nbr[k]], mirror[k], planes, a) - X[i, a]
                    for b in range(3):
                        B[a, b] += vol[nbr[k]] * d * grad0[k, b]
            if abs(_inv(B, Binv)) < 1e-8:
                status[i] = 1
            sx = sy = sz = 0.0
            for k in range(lo, hi):
                w = vol[nbr[k]]
                for b in range(3):
                    # (B^-T g)_b = sum_c Binv[c, b] g_c
                    G[k, b] = w * (Binv[0, b] * grad0[k, 0] + Binv[1, b] * grad0[k, 1]
                                   + Binv[2, b] * grad0[k, 2])
                sx += G[k, 0]
                sy += G[k, 1]
                sz += G[k, 2]
            Gsum[i, 0], Gsum[i, 1], Gsum[i, 2] = sx, sy, sz
    return status


@kernel(inline="always")
def _chunks(n):
    """Number of chunks of a chunked parallel loop, each allocating its scratch once: enough
    to balance 64 threads. The result does not depend on it (every particle is computed alone)."""
    return max(min(n, 512), 1)


@kernel(inline="always", fastmath=True)
def _deformation_at(i, u, v, offsets, nbr, mirror, G, F, L, Fd, Finv):
    """F_i = I + sum_j (u_j - u_i) (x) G_ij (exact as sum_j G_ij (x) dX_ij = I), its rate and
    L_i = dF_i/dt F_i^-1 into F[i], L[i]; Fd, Finv scratch. Returns det F_i."""
    s00 = s01 = s02 = s10 = s11 = s12 = s20 = s21 = s22 = 0.0
    d00 = d01 = d02 = d10 = d11 = d12 = d20 = d21 = d22 = 0.0
    ui0, ui1, ui2 = u[i, 0], u[i, 1], u[i, 2]
    vi0, vi1, vi2 = v[i, 0], v[i, 1], v[i, 2]
    for k in range(offsets[i], offsets[i + 1]):
        j = nbr[k]
        m = mirror[k]
        if m == 0:
            dx0 = u[j, 0] - ui0
            dx1 = u[j, 1] - ui1
            dx2 = u[j, 2] - ui2
            dv0 = v[j, 0] - vi0
            dv1 = v[j, 1] - vi1
            dv2 = v[j, 2] - vi2
        else:
            dx0 = _sign(m, 0) * u[j, 0] - ui0  # an image's displacement is M u_j
            dx1 = _sign(m, 1) * u[j, 1] - ui1
            dx2 = _sign(m, 2) * u[j, 2] - ui2
            dv0 = _sign(m, 0) * v[j, 0] - vi0
            dv1 = _sign(m, 1) * v[j, 1] - vi1
            dv2 = _sign(m, 2) * v[j, 2] - vi2
        g0 = G[k, 0]
        g1 = G[k, 1]
        g2 = G[k, 2]
        s00 += dx0 * g0
        s01 += dx0 * g1
        s02 += dx0 * g2
        s10 += dx1 * g0
        s11 += dx1 * g1
        s12 += dx1 * g2
        s20 += dx2 * g0
        s21 += dx2 * g1
        s22 += dx2 * g2
        d00 += dv0 * g0
        d01 += dv0 * g1
        d02 += dv0 * g2
        d10 += dv1 * g0
        d11 += dv1 * g1
        d12 += dv1 * g2
        d20 += dv2 * g0
        d21 += dv2 * g1
        d22 += dv2 * g2
    Fi = F[i]
    Fi[0, 0], Fi[0, 1], Fi[0, 2] = s00 + 1.0, s01, s02
    Fi[1, 0], Fi[1, 1], Fi[1, 2] = s10, s11 + 1.0, s12
    Fi[2, 0], Fi[2, 1], Fi[2, 2] = s20, s21, s22 + 1.0
    Fd[0, 0], Fd[0, 1], Fd[0, 2] = d00, d01, d02
    Fd[1, 0], Fd[1, 1], Fd[1, 2] = d10, d11, d12
    Fd[2, 0], Fd[2, 1], Fd[2, 2] = d20, d21, d22
    det = _inv(Fi, Finv)
    _matmul(Fd, Finv, L[i])
    return det


@kernel(parallel=True, fastmath=True)
def _deformation(pairs, u, v, F, L, J):
    """F, L = dF/dt F^-1 and J = det F of every particle from displacements u; returns min J."""
    offsets, nbr, mirror, G = pairs.offsets, pairs.nbr, pairs.mirror, pairs.G
    n = u.shape[0]
    nchunk = _chunks(n)
    for c in prange(nchunk):
        work = np.empty((2, 3, 3))
        for i in range(c * n // nchunk, (c + 1) * n // nchunk):
            J[i] = _deformation_at(i, u, v, offsets, nbr, mirror, G, F, L, work[0], work[1])
    return J.min() if n > 0 else np.inf


@kernel(parallel=True)
def _stress_update(stress, L, F, J, vol, material, model, params, state, dt, active, P, e_int):
    """Constitutive update of every ``active`` (continuum) particle, P = J sigma F^-T, and the
    stress work e_int."""
    n = stress.shape[0]
    nchunk = _chunks(n)
    for c in prange(nchunk):
        work = np.empty((WORK_MATRICES + 2, 3, 3))
        new = work[WORK_MATRICES]
        Finv = work[WORK_MATRICES + 1]
        for i in range(c * n // nchunk, (c + 1) * n // nchunk):
            if not active[i]:
                continue
            m = material[i]
            _update_stress(model[m], params[m], state[i], stress[i], L[i], dt, new, work)
            # stress power J sigma : D with the mid-step stress
            w = 0.0
            for a in range(3):
                for b in range(3):
                    w += 0.5 * (stress[i, a, b] + new[a, b]) * 0.5 * (L[i, a, b] + L[i, b, a])
            e_int[i] += dt * vol[i] * J[i] * w
            _inv(F[i], Finv)
            for a in range(3):
                for b in range(3):
                    P[i, a, b] = J[i] * (new[a, 0] * Finv[b, 0] + new[a, 1] * Finv[b, 1] + new[a, 2] * Finv[b, 2])
                    stress[i, a, b] = new[a, b]


@kernel(parallel=True)
def _pair_geometry(X, offsets, nbr, mirror, w0, planes, dX, hg_w):
    """Per pair (i, j): the reference separation dX = R(X_j) - X_i (R: the pair's reflection)
    and the hourglass weight W_ij / |dX|^2, both fixed for the run."""
    n = X.shape[0]
    for i in prange(n):
        for k in range(offsets[i], offsets[i + 1]):
            r2 = 0.0
            for a in range(3):
                d = _reflect(X[nbr[k]], mirror[k], planes, a) - X[i, a]
                dX[k, a] = d
                r2 += d * d
            hg_w[k] = w0[k] / r2 if r2 > 0.0 else 0.0


@kernel(inline="always")
def _separation(x, i, j, m, planes):
    """Current separation R(x_j) - x_i of pair (i, j) with reflection mask m."""
    if m == 0:
        return x[j, 0] - x[i, 0], x[j, 1] - x[i, 1], x[j, 2] - x[i, 2]
    return (_reflect(x[j], m, planes, 0) - x[i, 0], _reflect(x[j], m, planes, 1) - x[i, 1],
            _reflect(x[j], m, planes, 2) - x[i, 2])


@kernel(parallel=True, fastmath=True)
def _pair_coefficients(pairs, x, v, mass, vol, rho0, J, F, E, c, h, alpha_hg, hg_scale, av_alpha, av_beta,
                       c_hg, c_av):
    """The hourglass and viscous force of each pair along x_ij, f_i = c x_ij: hourglass control
    (its stiffness scaled by hg_scale_i hg_scale_j, i.e. max(1 - d, floor) per particle for
    damaged concrete, see _damage_scale) and Monaghan viscosity. Both are equal and opposite for
    the reverse pair (j, i) (for an image pair, mirrored), so only the pairs with j >= i are
    computed; the others are left 0 and read through the reverse index in _forces."""
    offsets, nbr, mirror, planes, dX, hg_w = pairs.offsets, pairs.nbr, pairs.mirror, pairs.planes, pairs.dX, pairs.hg_weight
    n = x.shape[0]
    eps_h2 = 0.01 * h * h
    use_av = av_alpha > 0.0 or av_beta > 0.0
    use_hg = alpha_hg > 0.0
    for i in prange(n):
        rho_i = rho0[i] / J[i]
        hg_i = -0.25 * alpha_hg * hg_scale[i] * vol[i]
        for k in range(offsets[i], offsets[i + 1]):
            j = nbr[k]
            m = mirror[k]
            c_hg[k] = 0.0
            c_av[k] = 0.0
            if j < i:
                continue
            # signs of the reflection M (all +1 for a real neighbour)
            s0 = _sign(m, 0)
            s1 = _sign(m, 1)
            s2 = _sign(m, 2)
            vj = vol[j]
            X0 = dX[k, 0]
            X1 = dX[k, 1]
            X2 = dX[k, 2]
            x0, x1, x2 = _separation(x, i, j, m, planes)
            r2 = x0 * x0 + x1 * x1 + x2 * x2
            if r2 == 0.0:
                continue
            # hourglass: error of the linear predictions F_i X_ij and (M F_j M) X_ij against
            # x_ij, projected on x_ij (Ganzenmueller 2015)
            if use_hg:
                e0 = (F[i, 0, 0] + F[j, 0, 0]) * X0 + (F[i, 0, 1] + s0 * s1 * F[j, 0, 1]) * X1 \
                    + (F[i, 0, 2] + s0 * s2 * F[j, 0, 2]) * X2 - 2.0 * x0
                e1 = (F[i, 1, 0] + s1 * s0 * F[j, 1, 0]) * X0 + (F[i, 1, 1] + F[j, 1, 1]) * X1 \
                    + (F[i, 1, 2] + s1 * s2 * F[j, 1, 2]) * X2 - 2.0 * x1
                e2 = (F[i, 2, 0] + s2 * s0 * F[j, 2, 0]) * X0 + (F[i, 2, 1] + s2 * s1 * F[j, 2, 1]) * X1 \
                    + (F[i, 2, 2] + F[j, 2, 2]) * X2 - 2.0 * x2
                c_hg[k] = hg_i * hg_scale[j] * vj * hg_w[k] * (E[i] + E[j]) * (e0 * x0 + e1 * x1 + e2 * x2) / r2
            # Monaghan artificial viscosity; (v_i - v_j) . (x_i - x_j)
            if use_av:
                vr = (v[i, 0] - s0 * v[j, 0]) * (-x0) + (v[i, 1] - s1 * v[j, 1]) * (-x1) \
                    + (v[i, 2] - s2 * v[j, 2]) * (-x2)
                if vr < 0.0:
                    r = np.sqrt(r2)
                    mu = h * vr / (r2 + eps_h2)
                    rho_bar = 0.5 * (rho_i + rho0[j] / J[j])
                    Pi = (-av_alpha * 0.5 * (c[i] + c[j]) * mu + av_beta * mu * mu) / rho_bar
                    # -m_i m_j Pi grad_i W, grad_i W = dW/dr (x_i - x_j) / r
                    c_av[k] = mass[i] * mass[j] * Pi * _dwdr(r, h) / r


@kernel(parallel=True, fastmath=True)
def _forces(pairs, x, v, vol, P, Gsum, c_hg, c_av, f_stress, f_hg, f_av, p_av):
    """Pair forces on every particle: the stress divergence, and the hourglass and viscous
    forces c x_ij of _pair_coefficients (of the pair itself if j >= i, else of its reverse);
    p_av_i = 1/2 sum_j c_ij x_ij . (v_i - M v_j), the particle's half of the power of its
    viscous pair forces (<= 0; sum_i p_av_i = sum_i f_av_i . v_i)."""
    offsets, nbr, mirror, planes, reverse, Grev = pairs.offsets, pairs.nbr, pairs.mirror, pairs.planes, pairs.reverse, pairs.Grev
    n = x.shape[0]
    for i in prange(n):
        fs0 = vol[i] * (P[i, 0, 0] * Gsum[i, 0] + P[i, 0, 1] * Gsum[i, 1] + P[i, 0, 2] * Gsum[i, 2])
        fs1 = vol[i] * (P[i, 1, 0] * Gsum[i, 0] + P[i, 1, 1] * Gsum[i, 1] + P[i, 1, 2] * Gsum[i, 2])
        fs2 = vol[i] * (P[i, 2, 0] * Gsum[i, 0] + P[i, 2, 1] * Gsum[i, 1] + P[i, 2, 2] * Gsum[i, 2])
        fh0 = fh1 = fh2 = 0.0
        fa0 = fa1 = fa2 = 0.0
        pa = 0.0
        for k in range(offsets[i], offsets[i + 1]):
            j = nbr[k]
            m = mirror[k]
            # signs of the reflection M (all +1 for a real neighbour)
            s0 = _sign(m, 0)
            s1 = _sign(m, 1)
            s2 = _sign(m, 2)
            # - V_j P_Rj G_(Rj, i) = - V_j M (P_j G_(j, Ri)); Grev[k] holds G_(j, Ri)
            g0 = Grev[k, 0]
            g1 = Grev[k, 1]
            g2 = Grev[k, 2]
            vj = vol[j]
            fs0 -= vj * s0 * (P[j, 0, 0] * g0 + P[j, 0, 1] * g1 + P[j, 0, 2] * g2)
            fs1 -= vj * s1 * (P[j, 1, 0] * g0 + P[j, 1, 1] * g1 + P[j, 1, 2] * g2)
            fs2 -= vj * s2 * (P[j, 2, 0] * g0 + P[j, 2, 1] * g1 + P[j, 2, 2] * g2)
            x0, x1, x2 = _separation(x, i, j, m, planes)
            owner = k if j >= i else reverse[k]
            ch = c_hg[owner]
            fh0 += ch * x0
            fh1 += ch * x1
            fh2 += ch * x2
            ca = c_av[owner]
            fa0 += ca * x0
            fa1 += ca * x1
            fa2 += ca * x2
            if ca != 0.0:
                pa += ca * (x0 * (v[i, 0] - s0 * v[j, 0]) + x1 * (v[i, 1] - s1 * v[j, 1]) + x2 * (v[i, 2] - s2 * v[j, 2]))
        p_av[i] = 0.5 * pa
        f_stress[i, 0] = fs0
        f_stress[i, 1] = fs1
        f_stress[i, 2] = fs2
        f_hg[i, 0] = fh0
        f_hg[i, 1] = fh1
        f_hg[i, 2] = fh2
        f_av[i, 0] = fa0
        f_av[i, 1] = fa1
        f_av[i, 2] = fa2


@kernel(inline="always", fastmath=True)
def _hourglass_stress_at(i, x, F, vol, E, alpha_hg, hg_scale, offsets, nbr, mirror, planes, dX, hg_w, q):
    """V_i Q_i into q[:3] and the direct force into q[3] for particle i (_hourglass_stress)."""
    q[:] = 0.0
    for k in range(offsets[i], offsets[i + 1]):
        j = nbr[k]
        m = mirror[k]
        kij = alpha_hg * 0.5 * (E[i] + E[j]) * hg_scale[i] * hg_scale[j] * vol[i] * vol[j] * hg_w[k]
        if kij == 0.0:
            continue
        s0 = _sign(m, 0)
        s1 = _sign(m, 1)
        s2 = _sign(m, 2)
        X0 = dX[k, 0]
        X1 = dX[k, 1]
        X2 = dX[k, 2]
        x0, x1, x2 = _separation(x, i, j, m, planes)
        # k_ij e_ij, e = 1/2 (F_i + M F_j M) X - x
        g0 = kij * (0.5 * ((F[i, 0, 0] + F[j, 0, 0]) * X0 + (F[i, 0, 1] + s0 * s1 * F[j, 0, 1]) * X1
                           + (F[i, 0, 2] + s0 * s2 * F[j, 0, 2]) * X2) - x0)
        g1 = kij * (0.5 * ((F[i, 1, 0] + s1 * s0 * F[j, 1, 0]) * X0 + (F[i, 1, 1] + F[j, 1, 1]) * X1
                           + (F[i, 1, 2] + s1 * s2 * F[j, 1, 2]) * X2) - x1)
        g2 = kij * (0.5 * ((F[i, 2, 0] + s2 * s0 * F[j, 2, 0]) * X0 + (F[i, 2, 1] + s2 * s1 * F[j, 2, 1]) * X1
                           + (F[i, 2, 2] + F[j, 2, 2]) * X2) - x2)
        q[0, 0] += 0.5 * g0 * X0
        q[0, 1] += 0.5 * g0 * X1
        q[0, 2] += 0.5 * g0 * X2
        q[1, 0] += 0.5 * g1 * X0
        q[1, 1] += 0.5 * g1 * X1
        q[1, 2] += 0.5 * g1 * X2
        q[2, 0] += 0.5 * g2 * X0
        q[2, 1] += 0.5 * g2 * X1
        q[2, 2] += 0.5 * g2 * X2
        q[3, 0] -= g0
        q[3, 1] -= g1
        q[3, 2] -= g2


@kernel(parallel=True, fastmath=True)
def _hourglass_stress(pairs, x, F, vol, E, alpha_hg, hg_scale, Q, f_direct):
    """Variational hourglass control, the energy E_hg = sum over pairs 1/2 k_ij |e_ij|^2 with
    e_ij = 1/2 (F_i + M F_j M) X_ij - x_ij (zero in any quadratic displacement field) and
    k_ij = alpha (E_i + E_j) / 2 s_i s_j V_i V_j W_ij / |X_ij|^2 (Ganzenmueller's stiffness, s
    the damage factors of _damage_scale). Per particle: the pseudo-stress Q_i = dE_hg/dF_i / V_i
    = sum_j k_ij e_ij (x) X_ij / (2 V_i) and the force of the explicit x_ij, -sum_j k_ij e_ij;
    the F part of -dE_hg/dx follows from Q as the stress divergence from P (_hourglass_forces)."""
    offsets, nbr, mirror, planes, dX, hg_w = pairs.offsets, pairs.nbr, pairs.mirror, pairs.planes, pairs.dX, pairs.hg_weight
    n = x.shape[0]
    nchunk = _chunks(n)
    for ch in prange(nchunk):
        q = np.empty((4, 3))
        for i in range(ch * n // nchunk, (ch + 1) * n // nchunk):
            _hourglass_stress_at(i, x, F, vol, E, alpha_hg, hg_scale, offsets, nbr, mirror, planes, dX, hg_w, q)
            for a in range(3):
                f_direct[i, a] = q[3, a]
                for b in range(3):
                    Q[i, a, b] = q[a, b] / vol[i]


@kernel(parallel=True, fastmath=True)
def _hourglass_forces(pairs, vol, Q, Gsum, f_direct, f_hg):
    """f_hg_i = f_direct_i + V_i Q_i Gsum_i - sum_j V_j M Q_j G_(j, Ri): -dE_hg/dx_i of
    _hourglass_stress, the F part assembled as the stress divergence of _forces."""
    offsets, nbr, mirror, Grev = pairs.offsets, pairs.nbr, pairs.mirror, pairs.Grev
    for i in prange(vol.shape[0]):
        f0 = f_direct[i, 0] + vol[i] * (Q[i, 0, 0] * Gsum[i, 0] + Q[i, 0, 1] * Gsum[i, 1] + Q[i, 0, 2] * Gsum[i, 2])
        f1 = f_direct[i, 1] + vol[i] * (Q[i, 1, 0] * Gsum[i, 0] + Q[i, 1, 1] * Gsum[i, 1] + Q[i, 1, 2] * Gsum[i, 2])
        f2 = f_direct[i, 2] + vol[i] * (Q[i, 2, 0] * Gsum[i, 0] + Q[i, 2, 1] * Gsum[i, 1] + Q[i, 2, 2] * Gsum[i, 2])
        for k in range(offsets[i], offsets[i + 1]):
            j = nbr[k]
            m = mirror[k]
            g0 = Grev[k, 0]
            g1 = Grev[k, 1]
            g2 = Grev[k, 2]
            vj = vol[j]
            f0 -= vj * _sign(m, 0) * (Q[j, 0, 0] * g0 + Q[j, 0, 1] * g1 + Q[j, 0, 2] * g2)
            f1 -= vj * _sign(m, 1) * (Q[j, 1, 0] * g0 + Q[j, 1, 1] * g1 + Q[j, 1, 2] * g2)
            f2 -= vj * _sign(m, 2) * (Q[j, 2, 0] * g0 + Q[j, 2, 1] * g1 + Q[j, 2, 2] * g2)
        f_hg[i, 0] = f0
        f_hg[i, 1] = f1
        f_hg[i, 2] = f2


@kernel(parallel=True)
def _accelerate(mass, f_stress, f_hg, f_av, f_contact, f_rebar, gravity, a):
    n = mass.shape[0]
    for i in prange(n):
        for k in range(3):
            a[i, k] = (f_stress[i, k] + f_hg[i, k] + f_av[i, k] + f_contact[i, k] + f_rebar[i, k]) / mass[i] \
                + gravity[k]


@kernel(parallel=True)
def _kick(v, a, half_dt, bc_mask, bc_velocity):
    n = v.shape[0]
    for i in prange(n):
        for k in range(3):
            if bc_mask[i, k]:
                v[i, k] = bc_velocity[i, k]
            else:
                v[i, k] += half_dt * a[i, k]


@kernel(parallel=True)
def _drift(X, u, x, v, dt):
    n = x.shape[0]
    for i in prange(n):
        for k in range(3):
            u[i, k] += dt * v[i, k]
            x[i, k] = X[i, k] + u[i, k]


@kernel(parallel=True)
def _work_rates(v, a, mass, gravity, f_hg, f_av, f_contact, bc_mask):
    """Power of hourglass, viscous, contact and gravity forces (sum_i f_i . v_i) and of the
    reactions that hold prescribed velocity components (-m_i a_i . v_i over those)."""
    n = v.shape[0]
    p_hg = 0.0
    p_av = 0.0
    p_c = 0.0
    p_g = 0.0
    p_bc = 0.0
    for i in prange(n):
        for k in range(3):
            p_hg += f_hg[i, k] * v[i, k]
            p_av += f_av[i, k] * v[i, k]
            p_c += f_contact[i, k] * v[i, k]
            p_g += mass[i] * gravity[k] * v[i, k]
            if bc_mask[i, k]:
                p_bc -= mass[i] * a[i, k] * v[i, k]
    return p_hg, p_av, p_c, p_g, p_bc


@kernel(parallel=True)
def _stable_dt(v, c, h, cfl):
    """dt = CFL min_i h / (c_i + |v_i|)."""
    n = v.shape[0]
    s = 0.0
    for i in prange(n):
        s = max(s, c[i] + np.sqrt(v[i, 0] ** 2 + v[i, 1] ** 2 + v[i, 2] ** 2))
    return cfl * h / s


@kernel()
def _first_nonfinite(x, v, stress):
    """Index of the first particle with a non-finite position, velocity or stress, else -1."""
    for i in range(x.shape[0]):
        s = 0.0
        for k in range(3):
            s += x[i, k] + v[i, k]
            for m in range(3):
                s += stress[i, k, m]
        if not np.isfinite(s):
            return i
    return -1


@kernel(parallel=True)
def _min_pair_distance(x, offsets, nbr, mirror):
    """Smallest current distance between real neighbour pairs (images excluded)."""
    n = x.shape[0]
    dmin = np.inf
    for i in prange(n):
        for k in range(offsets[i], offsets[i + 1]):
            if mirror[k] != 0:
                continue
            j = nbr[k]
            d = np.sqrt((x[j, 0] - x[i, 0]) ** 2 + (x[j, 1] - x[i, 1]) ** 2 + (x[j, 2] - x[i, 2]) ** 2)
            dmin = min(dmin, d)
    return dmin


@kernel(parallel=True)
def _kinetic_energy(mass, v):
    e = 0.0
    for i in prange(mass.shape[0]):
        e += 0.5 * mass[i] * (v[i, 0] ** 2 + v[i, 1] ** 2 + v[i, 2] ** 2)
    return e


@kernel(parallel=True)
def _damage_scale(state, active, floor, out):
    """max(1 - largest damage, floor) of each continuum particle (the hourglass stiffness
    factor)."""
    for i in prange(state.shape[0]):
        d = max(state[i, S_DAMAGE], state[i, S_DAMAGE + 1], state[i, S_DAMAGE + 2])
        out[i] = max(1.0 - d, floor) if active[i] else 0.0


@kernel(parallel=True)
def _principal_stress_range(stress):
    """Largest and smallest principal stress over all particles, Pa."""
    hi = -np.inf
    lo = np.inf
    for i in prange(stress.shape[0]):
        e0, _, e2 = _sym_eigvals(stress[i])
        hi = max(hi, e0)
        lo = min(lo, e2)
    return hi, lo
