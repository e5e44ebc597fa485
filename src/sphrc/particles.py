"""Particle data as a struct of arrays, and lattice generation.

Every per-particle field is one contiguous numpy array indexed by particle; the jitted kernels
take these arrays directly. ``X`` is the reference (t = 0) configuration of the
total-Lagrangian formulation, ``x`` the current one.
"""

from dataclasses import dataclass, field

import numpy as np

from .state import NSTATE, S_FRAME


@dataclass
class Particles:
    """Struct-of-arrays particle state (SI units)."""

    X: np.ndarray  # (N, 3) reference positions, m
    vol: np.ndarray  # (N,) reference volumes, m^3
    rho0: np.ndarray  # (N,) reference densities, kg/m^3
    material: np.ndarray  # (N,) int32 index into the material table
    spacing: float  # lattice spacing dx, m
    u: np.ndarray = field(init=False)  # displacements x - X, m
    x: np.ndarray = field(init=False)  # current positions, m
    v: np.ndarray = field(init=False)  # velocities, m/s
    a: np.ndarray = field(init=False)  # accelerations, m/s^2
    mass: np.ndarray = field(init=False)  # kg
    stress: np.ndarray = field(init=False)  # (N, 3, 3) Cauchy stress, tension positive, Pa
    F: np.ndarray = field(init=False)  # (N, 3, 3) deformation gradient
    L: np.ndarray = field(init=False)  # (N, 3, 3) velocity gradient, 1/s
    J: np.ndarray = field(init=False)  # (N,) det F
    P: np.ndarray = field(init=False)  # (N, 3, 3) first Piola-Kirchhoff stress J sigma F^-T, Pa
    state: np.ndarray = field(init=False)  # (N, NSTATE) material state rows, see state.py
    e_int: np.ndarray = field(init=False)  # (N,) internal (stress) work, J
    w_av: np.ndarray = field(init=False)  # (N,) work of the artificial-viscosity force on the particle, J
    f_hg: np.ndarray = field(init=False)  # (N, 3) hourglass-control force, N
    f_av: np.ndarray = field(init=False)  # (N, 3) artificial-viscosity force, N
    f_contact: np.ndarray = field(init=False)  # (N, 3) contact force, N
    f_rebar: np.ndarray = field(init=False)  # (N, 3) truss and bond forces of the reinforcement, N
    bc_mask: np.ndarray = field(init=False)  # (N, 3) bool: velocity component prescribed
    bc_velocity: np.ndarray = field(init=False)  # (N, 3) prescribed velocity, m/s

    def __post_init__(self):
        n = self.n
        self.X = np.ascontiguousarray(self.X, dtype=np.float64)
        self.u = np.zeros((n, 3))
        self.x = self.X.copy()
        self.v = np.zeros((n, 3))
        self.a = np.zeros((n, 3))
        self.mass = self.rho0 * self.vol
        self.stress = np.zeros((n, 3, 3))
        self.F = np.tile(np.eye(3), (n, 1, 1))
        self.L = np.zeros((n, 3, 3))
        self.J = np.ones(n)
        self.P = np.zeros((n, 3, 3))
        self.state = np.zeros((n, NSTATE))
        self.state[:, S_FRAME:S_FRAME + 9] = np.eye(3).ravel()
        self.e_int = np.zeros(n)
        self.w_av = np.zeros(n)
        self.f_hg = np.zeros((n, 3))
        self.f_av = np.zeros((n, 3))
        self.f_contact = np.zeros((n, 3))
        self.f_rebar = np.zeros((n, 3))
        self.bc_mask = np.zeros((n, 3), dtype=np.bool_)
        self.bc_velocity = np.zeros((n, 3))

    @property
    def n(self):
        return self.X.shape[0]


def lattice_cells(lower, upper, dx):
    """Counts and per-axis spacings of the cell-centred lattice filling [lower, upper] with
    spacings closest to dx."""
    lower, upper = np.asarray(lower, dtype=np.float64), np.asarray(upper, dtype=np.float64)
    counts = np.maximum(np.rint((upper - lower) / dx).astype(int), 1)
    return counts, (upper - lower) / counts


def box_lattice(lower, upper, spacing):
    """Cell-centred cubic lattice filling the box [lower, upper] exactly.

    Particles sit at lower + (i + 1/2) dx, so a box face can carry a symmetry plane without a
    particle lying on it. Each box edge must be a whole number of spacings.
    """
    lower = np.asarray(lower, dtype=np.float64)
    upper = np.asarray(upper, dtype=np.float64)
    counts = np.rint((upper - lower) / spacing).astype(np.int64)
    axes = [lower[k] + (np.arange(counts[k]) + 0.5) * spacing for k in range(3)]
    grid = np.meshgrid(*axes, indexing="ij")
    return np.stack([g.ravel() for g in grid], axis=1)


def line_points(p0, p1, spacing):
    """Cell-centred points on the segment p0-p1, spacing ~dx; returns (points, ds)."""
    length = np.linalg.norm(p1 - p0)
    n = max(int(np.rint(length / spacing)), 1)
    t = (np.arange(n) + 0.5) / n
    return p0 + t[:, None] * (p1 - p0), length / n
