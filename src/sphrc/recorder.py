"""The recorder: what a run measures and writes.

Every output interval it appends the energies, scalar measures, probe displacements and
velocities, the rigid bodies' forces and motion and the internal forces of the section cuts
(``section_cut.SectionCut``) to a ``history.History``; at the end (or at a snapshot) it
gives the per-particle and per-bar-element fields with CF attributes.
"""

import numpy as np

from . import tlsph
from .history import History
from .reinforcement import B_SLIP, B_TAU, E_EQPS, E_FAILED, E_SIGMA
from .section_cut import SectionCut
from .state import CONCRETE, P_HBAND, S_DAMAGE, S_EQPS, S_EVP, S_FAILED, S_KAPPA, S_RATE, S_UNCONVERGED, S_WD, S_WF, S_WP


class Recorder:
    """Measurements of one assembled model (``assembly.Assembly``)."""

    def __init__(self, model):
        self.model = model
        X = model.particles.X
        self.probe_index = np.array([int(np.argmin(np.linalg.norm(X - np.array(pt), axis=1)))
                                     for pt in model.probes.values()], dtype=np.int64)
        self.cuts = [SectionCut(X, model.particles.vol, model.active, model.particles.spacing, model.planes,
                                model.members, x) for x in model.sections.values()]
        self.history = History(list(model.probes), [r.name for r in model.rigid],
                               {name: cut.x for name, cut in zip(model.sections, self.cuts)})
        mats, p = model.materials, model.particles
        self.concrete = (mats.model[p.material] == CONCRETE) & model.active
        self.band = np.where(self.concrete, mats.params[p.material, P_HBAND], 0.0)  # crack band h, m

    def crack_opening(self):
        """(N, 3) largest crack opening reached along each crack normal, w_a = h d_a kappa_a:
        the crack band h times the crack strain d_a kappa_a (the strain beyond the softened
        elastic part (1 - d_a) kappa_a); w_a reaches w_u = 2 G_f / f_t exactly when d_a = 1,
        when the crack carries no stress."""
        st = self.model.particles.state
        return self.band[:, None] * st[:, S_DAMAGE:S_DAMAGE + 3] * st[:, S_KAPPA:S_KAPPA + 3]

    def open_crack_fraction(self):
        """Volume share of the concrete with a stress-free crack (d_a = 1 along some normal)."""
        p = self.model.particles
        vol = p.vol[self.concrete]
        if vol.size == 0:
            return 0.0
        free = p.state[self.concrete, S_DAMAGE:S_DAMAGE + 3].max(axis=1) >= 1.0
        return float(vol[free].sum() / vol.sum())

    def record(self, time, energies, step, dt, wall_force, wall_impulse):
        """Append one sample: ``energies`` (Simulation.energies) and the measures below."""
        m = self.model
        p, nl, st, bars = m.particles, m.nl, m.particles.state, m.members
        scal = dict(energies)
        scal.update(step=step, dt=dt,
                    min_pair_distance=tlsph._min_pair_distance(p.x, nl.offsets, nl.j, nl.mirror),
                    max_speed=float(np.sqrt((p.v ** 2).sum(axis=1)).max()),
                    min_jacobian=float(p.J.min()))
        scal["max_principal_stress"], scal["min_principal_stress"] = tlsph._principal_stress_range(p.stress)
        scal.update(plastic_work=float(st[:, S_WP] @ p.vol) + (bars.plastic_work() if bars else 0.0),
                    damage_dissipation=float(st[:, S_WD] @ p.vol),
                    friction_dissipation=float(st[:, S_WF] @ p.vol),
                    unconverged_returns=float(st[:, S_UNCONVERGED].sum()),
                    max_damage=float(st[:, S_DAMAGE:S_DAMAGE + 3].max()),
                    max_crack_opening=float(self.crack_opening().max()),
                    open_crack_fraction=self.open_crack_fraction(),
                    max_equivalent_plastic_strain=float(max(st[:, S_EQPS].max(),
                                                            bars.elem_state[:, E_EQPS].max() if bars else 0.0)),
                    min_volumetric_plastic_strain=float(st[:, S_EVP].min()),
                    max_bar_strain=float(bars.axial_strain().max()) if bars else 0.0,
                    bar_strain_jump=bars.zigzag() if bars else 0.0)
        idx = self.probe_index
        moving = [(b.center - b.start, b.velocity) if b.moving else (np.zeros(3), np.zeros(3)) for b in m.rigid]
        self.history.append(time, scal, p.x[idx] - p.X[idx], p.v[idx], wall_force.copy(), wall_impulse.copy(),
                            [d for d, _ in moving], [v for _, v in moving],
                            [cut.forces(p.x, p.stress, bars) for cut in self.cuts])

    def particle_fields(self):
        """Per-particle fields (dimension ``particle``) of the current state, with the
        reinforcement's per-element fields."""
        p, st, bars = self.model.particles, self.model.particles.state, self.model.members
        vec = ("particle", "component")
        i1 = np.trace(p.stress, axis1=1, axis2=2)
        dev = p.stress - i1[:, None, None] / 3 * np.eye(3)
        von_mises = np.sqrt(1.5 * (dev ** 2).sum(axis=(1, 2)))
        eqps = st[:, S_EQPS].copy()
        if bars is not None:  # a node shows the uniaxial stress of its elements (largest magnitude)
            sig = bars.node_values(bars.elem_state[:, E_SIGMA], p.n, lambda a, b: np.where(abs(b) > abs(a), b, a))
            nodes = bars.node
            i1[nodes], von_mises[nodes] = sig[nodes], np.abs(sig[nodes])
            eqps[nodes] = bars.node_values(bars.elem_state[:, E_EQPS], p.n)[nodes]
        return {
            "reference_position": _field(vec, p.X, "m", "particle position at t = 0"),
            "displacement": _field(vec, p.u, "m", "particle displacement at the end of the run"),
            "velocity": _field(vec, p.v, "m s-1", "particle velocity at the end of the run"),
            "material_index": _field("particle", p.material, "1", "index of the particle's material"),
            "pressure": _field("particle", -i1 / 3, "Pa", "pressure -I1/3 (compression positive)"),
            "von_mises_stress": _field("particle", von_mises, "Pa", "von Mises equivalent stress"),
            "damage": _field(("particle", "crack"), st[:, S_DAMAGE:S_DAMAGE + 3], "1",
                             "damage along the three crack normals"),
            "crack_opening": _field(("particle", "crack"), self.crack_opening(), "m",
                                    "largest crack opening reached along each crack normal, h d kappa"),
            "equivalent_plastic_strain": _field("particle", eqps, "1", "equivalent plastic strain (steel)"),
            "volumetric_plastic_strain": _field("particle", st[:, S_EVP], "1", "volumetric plastic strain"),
            "strain_rate": _field("particle", st[:, S_RATE], "s-1", "effective strain rate in the last step"),
            "particle_viscous_work": _field("particle", p.w_av, "J", "the particle's half of the work of its "
                                   "artificial-viscosity pair forces (<= 0: dissipated; sums to viscous_work of the "
                                   "modelled part within the time integration, about 1 %)"),
            "failed": _field("particle", st[:, S_FAILED], "1", "1 where the steel has fractured"),
            **self._member_fields(),
        }

    def _member_fields(self):
        """Per-element fields of the reinforcement (dimension ``bar_element``)."""
        bars, X = self.model.members, self.model.particles.X
        if bars is None:
            return {}
        el = "bar_element"
        mid = 0.5 * (X[bars.elem_a] + np.where(bars.elem_mirror[:, None] > 0, X[bars.elem_a], X[bars.elem_b]))
        es = bars.elem_state
        return {
            "bar_element_position": _field((el, "component"), mid, "m",
                                           "reference position of the element's first node and second node mean"),
            "bar_element_line": _field(el, bars.elem_line, "1", "reinforcement line of the element"),
            "bar_axial_strain": _field(el, bars.axial_strain(), "1", "axial strain l / L0 - 1 of the bar element"),
            "bar_axial_stress": _field(el, es[:, E_SIGMA], "Pa", "axial stress of the bar element"),
            "bar_plastic_strain": _field(el, es[:, E_EQPS], "1", "equivalent plastic strain of the bar element"),
            "bar_failed": _field(el, es[:, E_FAILED], "1", "1 where the bar element has fractured"),
            "bond_slip": _field("bar_node", bars.bond_state[:, B_SLIP], "m",
                                "slip of the bar node relative to the concrete"),
            "bond_stress": _field("bar_node", bars.bond_state[:, B_TAU], "Pa", "bond stress at the bar node"),
        }


def _field(dims, arr, units, long_name):
    """One output variable as (dims, a copy of the data, CF attributes): snapshots keep it."""
    return (dims, np.array(arr), {"units": units, "long_name": long_name})
