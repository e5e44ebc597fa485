"""Concrete: Drucker-Prager with a plane cap and orthotropic tensile damage (paper section 3).

Plasticity acts on the effective (undamaged) stress sigma_eff of an uncracked particle
(model-assumptions §3) and on the stress a cracked one carries (_cracked_return):

    f_DP = q + alpha I1 / 3 - k,    q = sqrt(3/2 s:s)                     (eq. 8)
    f_PC = -I1 - I1h(ev_p),         I1h = h' / (1 + exp(c ev_p))          (eqs. 9-10)

(h' / f'c: ``cap_height_factor``, 2.5 as printed; c: ``cap_strain_scale``, 1 as printed), or,
with ``cap_hardening: compaction``, the crush curve of Holmquist, Johnson & Cook (1993):
I1h = f'c + 3 H_p max(-ev_p, 0), compaction from the mean pressure f'c / 3 with the plastic
modulus H_p = H K / (K - H) of their crush-to-lock slope dp/dmu = H (``compaction_modulus``);
both associative. Tension belongs to the damage cut-off below, so DP acts on compression-side
states (trial I1 < 0); otherwise it would cap the effective stress of an open crack and spoil
the fracture energy. The returns are a radial return on DP with
dlambda = f_trial / (3G + K alpha^2), a purely volumetric return on the cap (the scalar
consistency equation solved by safeguarded Newton, its slope being eq. (11)'s hardening
term), and at their corner the cap's I1 with q on DP. Strengths scale with CDIF (k, h') at
the rate of compression, -min(eig D), and TDIF (f_t) at the rate of extension, max(eig D), each
clipped at 0: the rates of the uniaxial tests the DIF laws come from, so that a crack opening
sideways does not raise the compressive strength of the particle it splits.

Tension (eqs. 12-13): when the largest principal effective stress first exceeds f_t, the
principal frame is fixed as the crack frame (it co-rotates with the material spin; with
``crack_frame: rotating`` it is turned onto the principal frame of the effective stress at
every step, each normal following its eigenvector, Rots 1988's rotating crack). Along
each crack normal n_a the elastic strain of the tensile part of the effective stress,

    e_a+ = (<s_aa> - nu sum_(b != a) <s_bb>) / E,   s = the crack-frame effective stress,

(<x> = max(x, 0); Faria, Oliver & Cervera 1998 drive tensile damage by the positive effective
stress, so the Poisson expansion of a compression opens no crack) raises kappa_a, and kappa_a
gives a damage d_a in [0, 1] that never decreases:

    d = 1 - e_cr (e_u - kappa) / (kappa (e_u - e_cr)),   e_cr = f_t / E,  e_u = 2 G_f / (f_t h)

i.e. linear softening from f_t to zero over a crack band h = particle spacing, so that the
energy dissipated per unit crack area is G_f at any resolution (in uniaxial tension e_a+ is
the elastic strain, the lateral effective stresses being tensile). The stress uses the
elastic normal strains e_a along n_a (C^-1 sigma_eff): the stiffness is degraded
symmetrically, sigma = Phi C Phi e in the crack frame with Phi = diag(phi_a),
phi_a = sqrt(1 - d_a), the normal part acting on the opening strain only (a closed crack,
e_a <= 0, carries compression; see _degrade): a fully open crack transfers neither normal
stress nor the Poisson stress of its own opening, and the damage dissipation
psi(d_old) - psi(d_new) at fixed strain equals the stress work less the stored energy. Optionally (``crack_friction`` mu > 0) a closed crack carries the shear it
lost to damage back by Coulomb friction, up to mu times the compression across it and no
further than the Drucker-Prager cone (_crack_friction); its slip work counts as plastic work.

In a cracked particle the damage grows first, at the step's trial strain, and the yield surfaces
then see the degraded stress at the new damage: the effective stress across an open crack is the
fictitious tension of its opening, which would switch Drucker-Prager off (I1 > 0) and leave a
strut between open cracks elastic to 4 f'c. In a crack-strain decomposition the solid between
the cracks carries the nominal stress; this is that model's yield condition on the symmetric
degraded one.
"""

import numpy as np

from .jit import kernel
from .dif import _cdif, _tdif
from .linalg3 import _align_principal, _contract, _rotate, _sym_eig, _sym_eigvals
from .state import (P_ALPHA, P_CAPLAW, P_CAPSCALE, P_CRATE, P_E, P_FC, P_FT, P_G, P_GF, P_HBAND, P_HCAP,
                    P_FRICTION, P_K, P_KDP, P_LAM, P_NU, P_ROTATING, P_SHEAR, P_TRATE, S_CRACKED, S_DAMAGE, S_DIF_C, S_DIF_T,
                    S_EPSP, S_EVP, S_FRAME, S_KAPPA, S_SEFF, S_SLIP, S_UNCONVERGED, S_WD, S_WF, S_WP)


CAP_PRINTED, CAP_COMPACTION = 0, 1  # ``cap_hardening`` codes


@kernel(inline="always")
def _cap_i1h(law, hcap, scale, ev):
    """-I1 of the cap at ev_p: printed h' / (1 + exp(c ev)); compaction hcap + scale max(-ev, 0)."""
    if law == CAP_COMPACTION:
        return hcap + scale * max(-ev, 0.0)
    return hcap / (1.0 + np.exp(scale * ev))


@kernel(inline="always")
def _cap_slope(law, hcap, scale, ev):
    """-dI1h/dev_p, the cap's hardening (eq. 11's term for the printed cap)."""
    if law == CAP_COMPACTION:
        return scale if ev < 0.0 else 0.0
    e = np.exp(scale * ev)
    return hcap * scale * e / (1.0 + e) ** 2


@kernel()
def _cap_solve(i1_tr, ev_n, K, law, hcap, scale):
    """Volumetric plastic strain increment dev <= 0 with -(I1_tr - 3K dev) = I1h(ev_n + dev)."""
    lo = -(-i1_tr) / (3.0 * K) - 1.0  # g(lo) < 0: 3K dev alone outweighs -I1_tr
    hi = 0.0
    dev = 0.0
    for _ in range(100):
        g = -i1_tr + 3.0 * K * dev - _cap_i1h(law, hcap, scale, ev_n + dev)
        if abs(g) < 1e-12 * hcap:
            break
        if g > 0.0:
            hi = dev
        else:
            lo = dev
        dg = 3.0 * K + _cap_slope(law, hcap, scale, ev_n + dev)
        step = dev - g / dg
        dev = step if lo < step < hi else 0.5 * (lo + hi)
    return dev


@kernel()
def _return_map(s_tr, i1_tr, ev_n, G, K, alpha, k, law, hcap, scale, out):
    """Associative return of the trial stress onto DP / cap / corner; returns the surface hit
    (0 elastic, 1 DP, 2 cap, 3 corner, 4 apex); DP only for trial I1 < 0. ``s_tr`` deviator, ``out`` full stress."""
    q_tr = np.sqrt(1.5 * _contract(s_tr, s_tr))
    f_dp = q_tr + alpha * i1_tr / 3.0 - k
    f_cap = -i1_tr - _cap_i1h(law, hcap, scale, ev_n)
    q = q_tr
    i1 = i1_tr
    surface = 0
    if f_dp > 0.0 and i1_tr < 0.0:
        dl = f_dp / (3.0 * G + K * alpha * alpha)
        if q_tr - 3.0 * G * dl >= 0.0:
            q = q_tr - 3.0 * G * dl
            i1 = i1_tr - 3.0 * K * alpha * dl
            surface = 1
        else:  # beyond the apex: hydrostatic return to I1 = 3k / alpha
            q = 0.0
            i1 = 3.0 * k / alpha
            surface = 4
        ev = ev_n + (i1_tr - i1) / (3.0 * K)
        if -i1 > _cap_i1h(law, hcap, scale, ev):
            f_cap = 1.0  # the DP return crossed the cap: corner
    if f_cap > 0.0:
        dev = _cap_solve(i1_tr, ev_n, K, law, hcap, scale)
        i1 = i1_tr - 3.0 * K * dev
        q = q_tr
        surface = 2
        if q + alpha * i1 / 3.0 - k > 0.0:
            q = max(k - alpha * i1 / 3.0, 0.0)
            surface = 3
    ratio = q / q_tr if q_tr > 0.0 else 0.0
    for a in range(3):
        for b in range(3):
            out[a, b] = ratio * s_tr[a, b]
        out[a, a] += i1 / 3.0
    return surface


@kernel(inline="always")
def _softening_damage(kappa, e_cr, e_u):
    if kappa <= e_cr:
        return 0.0
    if kappa >= e_u:
        return 1.0
    return 1.0 - e_cr * (e_u - kappa) / (kappa * (e_u - e_cr))


@kernel()
def _concrete_update(prm, st, sig, D, Q, rate_c, rate_t, dt, out, work):
    """One step of the concrete model: ``st`` is the particle's state row (updated in place),
    ``sig`` the current (damaged) stress, D the rate of deformation, Q the step's incremental
    rotation (the crack frame and the effective stress co-rotate with it), ``rate_c`` and
    ``rate_t`` the rates of compression and extension (1/s) for CDIF and TDIF; ``work`` (9, 3, 3)
    scratch. An uncracked particle returns its effective stress (_return_map); a cracked one
    the stress it carries (_cracked_return)."""
    E, G, K, lam = prm[P_E], prm[P_G], prm[P_K], prm[P_LAM]
    fcu = prm[P_FC] / 1e6
    cdif = _cdif(rate_c, fcu) if prm[P_CRATE] > 0 else 1.0
    tdif = _tdif(rate_t, fcu) if prm[P_TRATE] > 0 else 1.0
    st[S_DIF_C] = cdif
    st[S_DIF_T] = tdif
    k = prm[P_KDP] * cdif
    hcap = prm[P_HCAP] * cdif
    ft = prm[P_FT] * tdif
    beta = prm[P_SHEAR]
    # elastic trial of the effective stress with the Jaumann rate
    seff = st[S_SEFF:S_SEFF + 9].reshape((3, 3))
    trd = D[0, 0] + D[1, 1] + D[2, 2]
    tr = work[0]
    _rotate(seff, Q, tr)
    for a in range(3):
        for b in range(3):
            tr[a, b] += dt * 2.0 * G * D[a, b]
        tr[a, a] += dt * lam * trd
    frame = st[S_FRAME:S_FRAME + 9].reshape((3, 3))
    loc = work[5]
    deps_p = work[3]
    uncracked = st[S_CRACKED] == 0.0  # at the step's start
    if uncracked:
        i1_tr = tr[0, 0] + tr[1, 1] + tr[2, 2]
        s_tr = work[1]
        for a in range(3):
            for b in range(3):
                s_tr[a, b] = tr[a, b] - (i1_tr / 3.0 if a == b else 0.0)
        new = work[2]
        _return_map(s_tr, i1_tr, st[S_EVP], G, K, prm[P_ALPHA], k, int(prm[P_CAPLAW]), hcap, prm[P_CAPSCALE], new)
        # plastic strain increment C^-1 : (trial - new)
        i1 = new[0, 0] + new[1, 1] + new[2, 2]
        dev = (i1_tr - i1) / (3.0 * K)
        for a in range(3):
            for b in range(3):
                d = (tr[a, b] - new[a, b]) / (2.0 * G)
                if a == b:
                    d = (tr[a, b] - i1_tr / 3.0 - new[a, b] + i1 / 3.0) / (2.0 * G) + dev / 3.0
                deps_p[a, b] = d
                st[S_EPSP + 3 * a + b] += d
        st[S_EVP] += dev
        for a in range(3):
            for b in range(3):
                seff[a, b] = new[a, b]
        # crack initiation: cheap closed form; the eigenvectors only on initiation
        if _sym_eigvals(new)[0] <= ft:
            for a in range(3):
                for b in range(3):
                    out[a, b] = new[a, b]
            st[S_WP] += _contract(new, deps_p)
            return
        _sym_eig(new, work[4, 0], frame)  # allocates, but only once per particle
        st[S_CRACKED] = 1.0
        _rotate(new, frame, loc)  # loc = frame sigma_eff frame^T
    else:
        # crack normals co-rotate: n <- Q n (rows of frame)
        rotated = work[4]
        for a in range(3):
            for b in range(3):
                rotated[a, b] = frame[a, 0] * Q[b, 0] + frame[a, 1] * Q[b, 1] + frame[a, 2] * Q[b, 2]
        for a in range(3):
            for b in range(3):
                frame[a, b] = rotated[a, b]
        _rotate(tr, frame, loc)
        if prm[P_ROTATING] > 0.0:
            _align_principal(loc, frame)
    # damage at fixed strain first, so that the plasticity then sees the stress carried
    _grow_damage(prm, st, loc, ft, work[6])
    nom, dep, dep_global = work[2], work[8], work[4]
    dev, converged = _cracked_return(loc, work[6, 2], E, prm[P_NU], lam, G, beta, prm[P_ALPHA], k,
                                     int(prm[P_CAPLAW]), hcap, prm[P_CAPSCALE], st[S_EVP], nom, work[7], work[1],
                                     dep, work[6, 0])
    if not converged:
        st[S_UNCONVERGED] += 1.0
    st[S_EVP] += dev
    st[S_WP] += _contract(nom, dep)
    _rotate(dep, frame.T, dep_global)
    _rotate(loc, frame.T, seff)
    for a in range(3):
        for b in range(3):
            st[S_EPSP + 3 * a + b] += dep_global[a, b]
    # the stress carried: the degraded stiffness, and friction on closed cracks
    eps, phi = work[6, 0], work[6, 2]
    _normal_strains(loc, E, prm[P_NU], eps)
    mu = prm[P_FRICTION]
    slip = st[S_SLIP:S_SLIP + 3]
    if mu > 0.0:
        eff = work[1]  # the effective shear in the crack frame, before _degrade overwrites it
        for a in range(3):
            for b in range(3):
                eff[a, b] = loc[a, b]
    _degrade(loc, eps, phi, lam, G, beta)
    if mu > 0.0:
        wf = _crack_friction(loc, eff, phi, st[S_DAMAGE:S_DAMAGE + 3], beta, mu, G, prm[P_ALPHA], k, slip, work[7])
        st[S_WF] += wf
        st[S_WP] += wf
    _rotate(loc, frame.T, out)  # back to the global frame: frame^T loc frame (a view, no copy)
    if uncracked:  # it cracked this step: the plastic work of its return, with the stress carried
        st[S_WP] += _contract(out, deps_p)


@kernel()
def _grow_damage(prm, st, loc, ft, vec):
    """Damage growth at fixed strain, ``loc`` the effective stress in the crack frame: kappa_a
    from the tensile part's elastic strain e_a+, d_a from _softening_damage, and the strain
    energy released, psi(d_old) - psi(d_new) (with the friction elements' when mu > 0), added
    to the damage dissipation. ``vec`` rows: e_a (C^-1 sigma_eff), phi_old, phi."""
    E, nu, lam, G, beta = prm[P_E], prm[P_NU], prm[P_LAM], prm[P_G], prm[P_SHEAR]
    eps, phi_old, phi = vec[0], vec[1], vec[2]
    _normal_strains(loc, E, nu, eps)
    e_cr = ft / E
    # the config rejects crack bands beyond the static snap-back limit; a large TDIF could still
    # push e_u below e_cr (at 2.4 x f_t for h > 0.28 m with the default concrete): then the
    # softening is as steep as it can be and dissipates less than G_f
    e_u = max(2.0 * prm[P_GF] / (ft * prm[P_HBAND]), 1.0000001 * e_cr)
    for a in range(3):
        drive = max(loc[a, a], 0.0)  # e_a+: the tensile part's elastic strain
        for b in range(3):
            if b != a:
                drive -= nu * max(loc[b, b], 0.0)
        if drive / E > st[S_KAPPA + a]:
            st[S_KAPPA + a] = drive / E
        phi_old[a] = np.sqrt(1.0 - st[S_DAMAGE + a])
        st[S_DAMAGE + a] = max(_softening_damage(st[S_KAPPA + a], e_cr, e_u), st[S_DAMAGE + a])
        phi[a] = np.sqrt(1.0 - st[S_DAMAGE + a])
    st[S_WD] += _degraded_energy(loc, eps, phi_old, lam, G, beta) - _degraded_energy(loc, eps, phi, lam, G, beta)
    if prm[P_FRICTION] > 0.0:
        slip = st[S_SLIP:S_SLIP + 3]
        st[S_WD] += _friction_energy(loc, phi_old, beta, G, slip) - _friction_energy(loc, phi, beta, G, slip)


@kernel(inline="always")
def _normal_strains(loc, E, nu, eps):
    """Elastic normal strains e_a = C^-1 sigma along the axes of ``loc`` (isotropic C)."""
    for a in range(3):
        eps[a] = (loc[a, a] - nu * (loc[0, 0] + loc[1, 1] + loc[2, 2] - loc[a, a])) / E


@kernel()
def _degraded_tangent(n, eps, phi, lam, G, beta, out):
    """out = D : n, D the stiffness of _degrade at fixed damage and crack state (crack frame):
    (D n)_aa = g_a' sum_b C_ab g_b' n_bb with g_a' = phi_a (open, e_a > 0) or 1 (closed), and
    (D n)_ab = max(phi_a phi_b, beta) 2G n_ab."""
    for a in range(3):
        s = 0.0
        for b in range(3):
            s += (lam + 2.0 * G if a == b else lam) * (phi[b] if eps[b] > 0.0 else 1.0) * n[b, b]
        out[a, a] = (phi[a] if eps[a] > 0.0 else 1.0) * s
        for b in range(3):
            if a != b:
                out[a, b] = _shear_factor(phi[a], phi[b], beta) * 2.0 * G * n[a, b]


@kernel()
def _cracked_return(loc, phi, E, nu, lam, G, beta, alpha, k, law, hcap, scale, ev_n, nom, n, dn, dep, eps):
    """Plasticity of a cracked particle on the stress it carries (crack frame, in place).

    ``loc``: the trial effective stress; on return C (e - de_p). The yield surfaces see the
    degraded stress nom = _degrade(loc) at the damage ``phi`` (already grown this step), not
    the effective one, whose normal component across an open crack is the fictitious tension of
    the opening (in a crack-strain decomposition the solid between the cracks carries the
    nominal stress). Cutting-plane return (Ortiz & Simo 1986) with the degraded stiffness D
    (_degraded_tangent):

        dlambda = f / (n : D : n + H),   nom -= dlambda D : n,   de_p += dlambda n,

    n = df/dsigma (DP: 3 s / 2q + alpha / 3 I, on compression-side states I1 < 0 as in
    _return_map; cap: -I, H = 3 x its hardening slope), the most violated surface first, until
    both hold to 1e-10 k; repeated from _degrade(loc) when the flow has opened or closed a
    crack (up to 20 passes). Without damage D = C and one step is the radial return. ``nom``
    holds the returned stress, ``dep`` de_p; returns its volumetric part and whether the last
    pass found the stress inside both surfaces (False: the passes or steps ran out, or the
    tangent lost its stiffness, and the stress is left where the return stopped)."""
    for a in range(3):
        for b in range(3):
            dep[a, b] = 0.0
    ev = ev_n
    converged = False
    for _ in range(20):  # passes: a crack that the flow opens or closes changes D
        _normal_strains(loc, E, nu, eps)
        for a in range(3):
            for b in range(3):
                nom[a, b] = loc[a, b]
        _degrade(nom, eps, phi, lam, G, beta)
        steps = 0
        inside = False
        for _ in range(100):
            i1 = nom[0, 0] + nom[1, 1] + nom[2, 2]
            for a in range(3):
                for b in range(3):
                    n[a, b] = nom[a, b] - (i1 / 3.0 if a == b else 0.0)
            q = np.sqrt(1.5 * _contract(n, n))
            f_dp = q + alpha * i1 / 3.0 - k if i1 < 0.0 else 0.0
            f_cap = -i1 - _cap_i1h(law, hcap, scale, ev)
            if max(f_dp, f_cap) <= 1e-10 * k:
                inside = True
                break
            hard = 0.0
            if f_dp >= f_cap:
                f = f_dp
                for a in range(3):
                    for b in range(3):
                        n[a, b] *= 1.5 / q
                    n[a, a] += alpha / 3.0
            else:
                f = f_cap
                for a in range(3):
                    for b in range(3):
                        n[a, b] = -1.0 if a == b else 0.0
                hard = 3.0 * _cap_slope(law, hcap, scale, ev)
            _degraded_tangent(n, eps, phi, lam, G, beta, dn)
            stiff = _contract(n, dn) + hard
            if stiff <= 0.0:
                break
            dl = f / stiff
            tr = dl * (n[0, 0] + n[1, 1] + n[2, 2])
            for a in range(3):
                for b in range(3):
                    nom[a, b] -= dl * dn[a, b]
                    dep[a, b] += dl * n[a, b]
                    loc[a, b] -= 2.0 * G * dl * n[a, b]
                loc[a, a] -= lam * tr
            ev += tr
            steps += 1
        if steps == 0:
            converged = inside
            break
    return ev - ev_n, converged


@kernel(inline="always")
def _g(e, phi):
    """Degraded normal strain: phi e while the crack is open (e > 0), e once it has closed."""
    return phi * e if e > 0.0 else e


@kernel(inline="always")
def _shear_factor(phi_a, phi_b, beta):
    """Factor on the shear stress sigma_eff_ab of a cracked particle: phi_a phi_b, but at least
    the shear retention beta."""
    return max(phi_a * phi_b, beta)


@kernel()
def _degrade(loc, eps, phi, lam, G, beta):
    """Stress of the symmetrically degraded stiffness in the crack frame, in place:

        sigma_aa = g_a' sum_b C_ab g_b,   g_a = phi_a e_a (open) or e_a (closed),
        sigma_ab = max(phi_a phi_b, beta) sigma_eff_ab  (a != b),   C_aa = lam + 2G, C_ab = lam

    i.e. sigma = d psi / d e with psi = _degraded_energy, continuous in e, so opening and closing
    a crack at fixed damage does no net work. A fully open crack (phi_a = 0) carries no normal
    stress, no lateral (Poisson) stress from its own opening and only the retained shear
    beta sigma_eff_ab; a closed crack carries compression."""
    for a in range(3):
        s = 0.0
        for b in range(3):
            s += (lam + 2.0 * G if a == b else lam) * _g(eps[b], phi[b])
        loc[a, a] = (phi[a] if eps[a] > 0.0 else 1.0) * s
    for a in range(3):
        for b in range(3):
            if a != b:
                loc[a, b] *= _shear_factor(phi[a], phi[b], beta)


@kernel()
def _degraded_energy(loc, eps, phi, lam, G, beta):
    """Strain energy density 1/2 g . C g + sum_(a != b) max(phi_a phi_b, beta) s_ab^2 / 4G (see
    _degrade), with ``loc`` the effective stress in the crack frame."""
    w = 0.0
    for a in range(3):
        ga = _g(eps[a], phi[a])
        for b in range(3):
            if a == b:
                w += 0.5 * (lam + 2.0 * G) * ga * ga
            else:
                w += 0.5 * lam * ga * _g(eps[b], phi[b]) + 0.5 * _shear_factor(phi[a], phi[b], beta) * loc[a, b] ** 2 / (2.0 * G)
    return w


@kernel(inline="always")
def _pair(k):
    """Crack-frame index pair (a, b) of slip component k: (0, 1), (0, 2), (1, 2)."""
    return (0, 1) if k == 0 else ((0, 2) if k == 1 else (1, 2))


@kernel()
def _friction_energy(eff, phi, beta, G, slip):
    """Strain energy of the stick-slip elements, sum_k (1 - f_k) (sigma_eff_ab - 2 G s_k)^2 / 2G
    with f_k = max(phi_a phi_b, beta) (see _crack_friction)."""
    w = 0.0
    for k in range(3):
        a, b = _pair(k)
        t = eff[a, b] - 2.0 * G * slip[k]
        w += (1.0 - _shear_factor(phi[a], phi[b], beta)) * t * t / (2.0 * G)
    return w


@kernel()
def _crack_friction(loc, eff, phi, damage, beta, mu, G, alpha, k, slip, tc):
    """Coulomb friction across closed cracks, in place on the degraded crack-frame stress
    ``loc`` (from _degrade); returns the slip work per unit volume of the step.

    The shear that damage removes, (1 - f) sigma_eff_ab with f = max(phi_a phi_b, beta), comes
    back through a stick-slip element of stiffness (1 - f) 2G and slip strain s (state):

        t = (1 - f) (sigma_eff_ab - 2 G s),   |t| <= mu p,   p = compression across the cracked
        plane(s) a, b (largest of -sigma_aa, -sigma_bb over those with d > 0, else 0),

    returned by slip, ds = (t_trial - t) / ((1 - f) 2G), work 2 t ds (sigma_ab and sigma_ba).
    An open crack (p = 0) carries none of it; a closed, pressed crack sticks (full shear
    stiffness) until mu p, then slides (Coulomb; e.g. Eurocode 2 EN 1992-1-1 6.2.5).

    The friction carries no more than the solid around the crack: the plastic return
    (_cracked_return) saw the stress without it, so where the stress with it lies outside
    Drucker-Prager (q > k - alpha I1 / 3 on I1 < 0), all three t are scaled by the one factor
    lambda in [0, 1) that puts it on the cone (q^2 is quadratic in lambda; I1 is unchanged),
    the rest being slip as above. ``tc`` (3, 3) scratch."""
    w = 0.0
    for m in range(3):
        a, b = _pair(m)
        c = 1.0 - _shear_factor(phi[a], phi[b], beta)
        tc[0, m] = 0.0
        tc[1, m] = c
        if c <= 0.0:
            continue
        p = 0.0
        if damage[a] > 0.0 and -loc[a, a] > p:
            p = -loc[a, a]
        if damage[b] > 0.0 and -loc[b, b] > p:
            p = -loc[b, b]
        t = c * (eff[a, b] - 2.0 * G * slip[m])
        limit = mu * p
        if abs(t) > limit:
            tn = limit if t > 0.0 else -limit
            ds = (t - tn) / (2.0 * G * c)
            slip[m] += ds
            w += 2.0 * tn * ds
            t = tn
        tc[0, m] = t
        loc[a, b] += t
        loc[b, a] += t
    i1 = loc[0, 0] + loc[1, 1] + loc[2, 2]
    q_max = k - alpha * i1 / 3.0
    if i1 >= 0.0 or q_max <= 0.0:
        return w
    # q^2(lambda) = 1.5 (s_aa s_aa + 2 sum_m (sigma0_m + lambda t_m)^2), sigma0 the shear without friction
    qa = 0.0
    qb = 0.0
    qc = 0.0
    for a in range(3):
        sa = loc[a, a] - i1 / 3.0
        qc += 1.5 * sa * sa
    for m in range(3):
        a, b = _pair(m)
        s0 = loc[a, b] - tc[0, m]
        qa += 3.0 * tc[0, m] * tc[0, m]
        qb += 6.0 * s0 * tc[0, m]
        qc += 3.0 * s0 * s0
    if qa + qb + qc <= q_max * q_max or qa == 0.0:
        return w
    disc = qb * qb - 4.0 * qa * (qc - q_max * q_max)
    scale = max((-qb + np.sqrt(max(disc, 0.0))) / (2.0 * qa), 0.0) if qc < q_max * q_max else 0.0
    for m in range(3):
        t = tc[0, m]
        if t == 0.0:
            continue
        a, b = _pair(m)
        tn = scale * t
        ds = (t - tn) / (2.0 * G * tc[1, m])
        slip[m] += ds
        w += 2.0 * tn * ds
        loc[a, b] -= t - tn
        loc[b, a] -= t - tn
    return w
