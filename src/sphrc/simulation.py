"""The integrator: the time loop that calls the physics steps on an assembled model.

Time integration is velocity Verlet (kick-drift-kick) with dt = CFL min h / (c + |v|), and
with rigid bodies also dt <= dx / sqrt(kappa E / rho) (the penalty springs):

    v^(n+1/2) = v^n + dt/2 a^n;   x^(n+1) = x^n + dt v^(n+1/2);
    F, L from (x^(n+1), v^(n+1/2));  sigma^(n+1) by the Jaumann update;
    a^(n+1) from the forces;       v^(n+1) = v^(n+1/2) + dt/2 a^(n+1).

The work of every non-stress force is integrated with the trapezoidal rule along the actual
path, so the energy balance E_kin + E_int - sum(W) = E_kin(0) is a genuine check.
"""

import os
import sys
import time as wallclock

import numba
import numpy as np
from tqdm import tqdm

from . import tlsph
from .assembly import box_model
from .checkpoint import PARTICLE_FIELDS, RunInterrupted, history_arrays, restore_history
from .config import load_case
from .recorder import Recorder
from .reinforcement import _bond_forces, _truss_forces


class InstabilityError(RuntimeError):
    """The state became non-finite at simulated ``time`` (the message names the step and the
    particle); the run's history up to that point stays on the simulation."""

    def __init__(self, message, time):
        super().__init__(message)
        self.time = time


class Simulation:
    """The integrator of one SPH run: it advances an assembled model (``assembly.Assembly``) in
    time, keeps its energy bookkeeping and hands measurements to a ``recorder.Recorder``.

    ``Simulation(case)`` validates a box case (schemas/case.schema.yaml) and assembles its
    lattice (``assembly.box_model``); a model assembled elsewhere (``impact.ImpactSimulation``,
    a drop-weight specimen) comes with its already validated case."""

    def __init__(self, case, model=None):
        if model is None:
            case = load_case(case)
            model = box_model(case)
        self.case, self.assembly = case, model
        # the pieces a caller reads by name
        self.particles, self.materials, self.nl = model.particles, model.materials, model.nl
        self.members, self.rigid, self.h = model.members, model.rigid, model.h
        self.recorder = Recorder(model)
        self.history = self.recorder.history
        self._planes = model.pairs.planes  # the plane coordinates with NaN as 0, as the kernels take them
        n, pairs = model.particles.n, model.nl.pairs
        self._hg_scale = np.ones(n)  # hourglass stiffness factors (tlsph._damage_scale)
        self._hg_Q, self._hg_direct = np.zeros((n, 3, 3)), np.zeros((n, 3))  # variational hourglass: Q, direct force
        self._pair_c_hg = np.empty(pairs)  # hourglass and viscous coefficients per pair
        self._pair_c_av = np.empty(pairs)
        self.time = 0.0
        self._next_output = 0.0
        self.wall_time = 0.0  # wall-clock seconds of the time loop (all segments of a restarted run)
        self.wall_time_before = 0.0  # of the segments before the latest restart
        self.step_count = 0
        self.dt = 0.0
        self._dt0 = None
        self.work = dict(hourglass_work=0.0, viscous_work=0.0, contact_work=0.0, gravity_work=0.0,
                         boundary_work=0.0, bond_work=0.0)
        self.wall_force = np.zeros((len(self.rigid), 3))
        self.wall_impulse = np.zeros((len(self.rigid), 3))
        self.f_stress = np.zeros((n, 3))
        self._av_power = np.zeros(n)  # per-particle viscous power of the last force evaluation
        self._initial_energy = None  # set by start(), once the initial state is final

    def start(self):
        """Evaluate the initial state; called by the first step() or record().

        Fields such as ``particles.v`` may be edited between construction and start."""
        self._update_deformation()
        self._compute_forces()
        self._initial_energy = self.kinetic_energy()

    # --- physics steps -------------------------------------------------------------------
    def _update_deformation(self):
        p = self.particles
        return tlsph._deformation(self.assembly.pairs, p.u, p.v, p.F, p.L, p.J)

    def _compute_forces(self, dt=0.0):
        """Forces and accelerations of the current state; with dt > 0 the reinforcement's
        element and bond states advance by dt. Returns the bond work increment."""
        p, s, el = self.particles, self.case["solver"], self.materials
        p.f_contact[:] = 0.0
        contact = self.assembly.contact
        x, v, f = contact.points(p)
        for k, body in enumerate(self.rigid):
            self.wall_force[k] = body.contact(x, v, contact.stiffness, contact.radius, f)
        contact.finish(p)
        av = s["artificial_viscosity"]
        tlsph._damage_scale(p.state, self.assembly.active, s["hourglass_damage_floor"], self._hg_scale)
        self._pair_forces(self._hg_scale, av["alpha"], av["beta"])
        dw_bond = 0.0
        p.f_rebar[:] = 0.0
        m = self.members
        if m is not None:
            _truss_forces(p.x, p.v, m.elem_a, m.elem_b, m.elem_mirror, self._planes, m.elem_area,
                          m.elem_length, m.elem_material, el.model, el.params, m.elem_state, dt, p.f_rebar, p.e_int)
            dw_bond = _bond_forces(p.u, m.node, m.tangent, m.perimeter_length, m.transverse_stiffness,
                                   m.bond_offsets, m.bond_j, m.bond_mirror, m.bond_phi, m.bond_params,
                                   m.bond_state, dt > 0.0, p.f_rebar)
        tlsph._accelerate(p.mass, self.f_stress, p.f_hg, p.f_av, p.f_contact, p.f_rebar, self.assembly.gravity, p.a)
        return dw_bond

    def _pair_forces(self, hg_scale, av_alpha, av_beta):
        """Stress-divergence, hourglass and viscous forces into f_stress, f_hg and f_av
        (tlsph._pair_coefficients, then tlsph._forces; the variational hourglass form by
        tlsph._hourglass_stress and _hourglass_forces) for the current deformation and stress."""
        p, el, m, s = self.particles, self.materials, self.assembly, self.case["solver"]
        variational = s["hourglass_form"] == "variational"
        alpha_hg = s["hourglass_coefficient"]
        tlsph._pair_coefficients(m.pairs, p.x, p.v, p.mass, p.vol, p.rho0, p.J, p.F, el.E, el.c, self.h,
                                 0.0 if variational else alpha_hg, hg_scale, av_alpha, av_beta,
                                 self._pair_c_hg, self._pair_c_av)
        tlsph._forces(m.pairs, p.x, p.v, p.vol, p.P, m.Gsum, self._pair_c_hg, self._pair_c_av, self.f_stress, p.f_hg,
                      p.f_av, self._av_power)
        if variational:
            Q, fd = self._hg_Q, self._hg_direct
            tlsph._hourglass_stress(m.pairs, p.x, p.F, p.vol, el.E, alpha_hg, hg_scale, Q, fd)
            tlsph._hourglass_forces(m.pairs, p.vol, Q, m.Gsum, fd, p.f_hg)

    def _power(self):
        """Power of each recorded work; moving rigid bodies add the contact reaction and gravity
        acting on them."""
        p = self.particles
        pw = np.array(tlsph._work_rates(p.v, p.a, p.mass, self.assembly.gravity, p.f_hg, p.f_av, p.f_contact,
                                        p.bc_mask))
        for k, body in enumerate(self.rigid):
            if body.moving and not body.kinematic:  # a driven body's work stays in contact_work
                pw[2] -= self.wall_force[k] @ body.velocity
                pw[3] += body.mass * self.assembly.gravity @ body.velocity
        return pw

    def _kick_rigid(self, half_dt):
        for k, body in enumerate(self.rigid):
            if body.moving and not body.kinematic:
                body.velocity = body.velocity + half_dt * (self.assembly.gravity - self.wall_force[k] / body.mass)

    def step(self):
        """Advance one time step."""
        if self._initial_energy is None:
            self.start()
        p, el = self.particles, self.materials
        dt = min(tlsph._stable_dt(p.v, el.c, self.h, self.case["solver"]["cfl"]), self.assembly.dt_contact)
        tlsph._kick(p.v, p.a, 0.5 * dt, p.bc_mask, p.bc_velocity)
        self._kick_rigid(0.5 * dt)
        p_old = self._power()
        force_old = self.wall_force.copy()
        tlsph._drift(p.X, p.u, p.x, p.v, dt)
        for body in self.rigid:
            if body.moving:
                body.center = body.center + dt * body.velocity
        jmin = self._update_deformation()
        tlsph._stress_update(p.stress, p.L, p.F, p.J, p.vol, p.material, el.model, el.params, p.state,
                             dt, self.assembly.active, p.P, p.e_int)
        dw_bond = self._compute_forces(dt)
        self.wall_impulse += 0.5 * dt * (force_old + self.wall_force)
        dw = 0.5 * dt * (p_old + self._power())
        p.w_av += dt * self._av_power  # per particle at the force evaluation (the totals: trapezoid)
        for k, key in enumerate(("hourglass_work", "viscous_work", "contact_work", "gravity_work",
                                 "boundary_work")):
            self.work[key] += dw[k]
        self.work["bond_work"] += dw_bond
        tlsph._kick(p.v, p.a, 0.5 * dt, p.bc_mask, p.bc_velocity)
        self._kick_rigid(0.5 * dt)
        self.dt = dt
        self.time += dt
        self.step_count += 1
        if self._dt0 is None:
            self._dt0 = dt
        bad = tlsph._first_nonfinite(p.x, p.v, p.stress)
        if bad >= 0:
            self._unstable(bad, "has a non-finite position, velocity or stress")
        if not jmin > 0.0:
            bad = int(np.argmin(p.J))
            self._unstable(bad, f"is inverted (det F = {p.J[bad]:.3g})")
        supplied = (self._initial_energy + max(self.work["gravity_work"], 0.0)
                    + max(self.work["boundary_work"], 0.0))
        if supplied > 0.0 and self.work["hourglass_work"] > self.case["solver"]["hourglass_release_limit"] * supplied:
            bad = int(np.argmax((p.f_hg * p.v).sum(axis=1)))
            self._unstable(bad, f"receives the most hourglass power: the hourglass forces have done "
                                f"{self.work['hourglass_work']:.4g} J of net work on the particles, more than "
                                f"solver.hourglass_release_limit = {self.case['solver']['hourglass_release_limit']:g} "
                                f"of the {supplied:.4g} J supplied (they are feeding the motion)")
        if dt < 1e-3 * self._dt0:
            bad = int(np.argmax((p.v ** 2).sum(axis=1)))
            self._unstable(bad, f"moves at {np.linalg.norm(p.v[bad]):.3g} m/s: the time step collapsed "
                                f"to {dt:.3g} s ({dt / self._dt0:.1e} of the first one)")

    def _unstable(self, particle, what):
        raise InstabilityError(
            f"run became unstable at step {self.step_count}, t = {self.time:.6e} s: particle {particle} "
            f"(reference position {self.particles.X[particle].tolist()} m) {what}", self.time)

    # --- measurements --------------------------------------------------------------------
    def kinetic_energy(self):
        """Kinetic energy of the particles and of the moving rigid bodies, J."""
        p = self.particles
        rigid = sum(0.5 * b.mass * b.velocity @ b.velocity for b in self.rigid if b.moving and not b.kinematic)
        return tlsph._kinetic_energy(p.mass, p.v) + rigid

    def energies(self):
        ek = self.kinetic_energy()
        eint = float(self.particles.e_int.sum())
        err = ek + eint - sum(self.work.values()) - self._initial_energy
        return dict(kinetic_energy=ek, internal_energy=eint, energy_error=err, **self.work)

    def record(self):
        """Append the current state to the history (recorder.Recorder.record)."""
        if self._initial_energy is None:
            self.start()
        self.recorder.record(self.time, self.energies(), self.step_count, self.dt, self.wall_force,
                             self.wall_impulse)

    def particle_fields(self):
        """Per-particle fields of the current state for the output file."""
        return self.recorder.particle_fields()

    def to_dataset(self):
        """Histories and end-of-run particle fields as one Dataset."""
        return self.history.to_dataset(self.particle_fields())

    # --- checkpoint / restart ------------------------------------------------------------
    def checkpoint_state(self):
        """Everything that evolves, as named arrays (see checkpoint.Checkpointer)."""
        if self._initial_energy is None:
            self.start()
        p = self.particles
        out = {f"particles_{k}": getattr(p, k) for k in PARTICLE_FIELDS}
        out.update(f_stress=self.f_stress, wall_force=self.wall_force, wall_impulse=self.wall_impulse,
                   rigid_center=np.array([b.center if b.moving else np.zeros(3) for b in self.rigid]).reshape(-1, 3),
                   rigid_start=np.array([b.start if b.moving else np.zeros(3) for b in self.rigid]).reshape(-1, 3),
                   rigid_velocity=np.array([b.velocity if b.moving else np.zeros(3) for b in self.rigid]).reshape(-1, 3),
                   work=np.array(list(self.work.values())), _threads=numba.get_num_threads(),
                   clock=np.array([self.time, self._next_output, self.dt, self._dt0, self._initial_energy,
                                   self.wall_time]),
                   step_count=np.array(self.step_count), **history_arrays(self.history))
        if self.members is not None:
            out.update(members_elem_state=self.members.elem_state, members_bond_state=self.members.bond_state)
        return out

    def restore_state(self, data):
        """Put the state of ``checkpoint_state`` back."""
        p = self.particles
        for k in PARTICLE_FIELDS:
            getattr(p, k)[...] = data[f"particles_{k}"]
        self.f_stress[...] = data["f_stress"]
        if self.members is not None:
            self.members.elem_state[...] = data["members_elem_state"]
            self.members.bond_state[...] = data["members_bond_state"]
        self.wall_force[...] = data["wall_force"]
        self.wall_impulse[...] = data["wall_impulse"]
        for k, body in enumerate(self.rigid):
            if body.moving:
                body.center, body.start = data["rigid_center"][k].copy(), data["rigid_start"][k].copy()
                body.velocity = data["rigid_velocity"][k].copy()
        self.work = dict(zip(self.work, data["work"].tolist()))
        (self.time, self._next_output, self.dt, self._dt0, self._initial_energy,
         self.wall_time_before) = data["clock"].tolist()
        self.step_count = int(data["step_count"])
        restore_history(self.history, data)

    def run(self, progress=True, checkpointer=None):
        """Run to ``time.end``, recording every ``time.output_interval`` and checkpointing when
        ``checkpointer`` says so; returns the History. A restored run continues where its
        checkpoint left off."""
        t_end = self.case["time"]["end"]
        interval = self.case["time"]["output_interval"]
        # on a terminal the bar redraws every 0.5 s; a log file gets a line every 15 s instead
        tty = sys.stderr.isatty()
        shown = self.time * 1e3  # a restarted run starts part-way
        bar = tqdm(total=round(t_end * 1e3, 9), initial=shown, unit="ms", disable=not progress, leave=True,
                   mininterval=0, file=sys.stderr if tty or not progress else open(os.devnull, "w"),
                   bar_format="{l_bar}{bar}| {n:.4f}/{total:.4f} ms simulated [{elapsed}<{remaining}{postfix}]")
        t0 = wallclock.perf_counter()
        last_shown = t0
        every = 0.5 if tty else 15.0
        steps0 = self.step_count
        try:
            while True:
                if self.time >= self._next_output - 1e-12 * t_end:
                    self.record()
                    self._next_output += interval
                if self.time >= t_end * (1 - 1e-12):
                    break
                if checkpointer is not None and checkpointer.due(self):
                    self.wall_time = self.wall_time_before + wallclock.perf_counter() - t0
                    path = checkpointer.save(self)
                    if checkpointer.requested:
                        raise RunInterrupted(f"stopped on request at step {self.step_count}, t = "
                                             f"{self.time:.6e} s; checkpoint {path}")
                self.step()
                now = wallclock.perf_counter()
                if progress and now - last_shown > every:
                    bar.set_postfix_str(f"{(self.step_count - steps0) / (now - t0):.0f} steps/s")
                    bar.update(self.time * 1e3 - shown)
                    shown = self.time * 1e3
                    last_shown = now
                    if not tty:
                        print(bar, file=sys.stderr, flush=True)
        finally:
            if progress:
                elapsed = max(wallclock.perf_counter() - t0, 1e-9)
                bar.set_postfix_str(f"{(self.step_count - steps0) / elapsed:.0f} steps/s", refresh=False)
                bar.update(min(self.time, t_end) * 1e3 - shown)
                if not tty:
                    print(bar, file=sys.stderr, flush=True)
                bar.close()
                if not tty:
                    bar.fp.close()
            self.wall_time = self.wall_time_before + wallclock.perf_counter() - t0
        return self.history
