"""Model assembly: everything of a run that is fixed before its first step.

An ``Assembly`` holds the bodies (particles, material table, reinforcement members, rigid
bodies), their relations (neighbour list, corrected gradient weights, per-pair geometry) and
the observers (probe points, section cuts); the integrator (``simulation.Simulation``)
advances it in time and the recorder (``recorder.Recorder``) measures it. ``assemble`` builds
one from particles made by any generator: ``box_model`` fills a case's box,
``impact.ImpactSimulation`` a specimen's beam.
"""

from dataclasses import dataclass, field

import numpy as np

from . import tlsph
from .bond import BP_K0
from .config import ConfigError, check_material
from .contact import RigidPlane, RigidSphere
from .contact_points import FaceContact, ParticleContact, contact_points
from .materials import MaterialTable
from .neighbours import NeighbourList, build_neighbours, reverse_pairs
from .particles import Particles, box_lattice, lattice_cells, line_points
from .reinforcement import Members, build_members
from .state import P_E, P_RHO


@dataclass
class Assembly:
    """A model ready to integrate (SI units)."""

    particles: Particles
    materials: MaterialTable
    h: float  # smoothing length, m
    planes: np.ndarray  # symmetry-plane coordinate on x, y, z (NaN: none)
    active: np.ndarray  # (N,) bool: the particle belongs to the SPH continuum (not a bar node)
    nl: NeighbourList  # pairs of the continuum
    members: Members | None  # bonded truss members of the reinforcement
    pairs: tlsph.Pairs  # what the per-step kernels need of the pairs: rows, geometry, weights G_ij, G_ji
    Gsum: np.ndarray  # (N, 3) sum_j G_ij per particle
    contact: ParticleContact | FaceContact  # the points at which rigid bodies touch the body
    dt_contact: float  # time-step limit of the penalty and bond springs, s
    rigid: list  # rigid bodies (contact.RigidPlane, RigidCylinder, RigidSphere)
    probes: dict  # name: reference point of a recorded displacement and velocity
    solver: dict  # the case's validated solver section
    gravity: np.ndarray  # (3,) m/s^2
    sections: dict = field(default_factory=dict)  # name: reference x of a cut whose N, V, M are recorded


def gradient_weights(particles, nl, h, planes, correction):
    """Per-pair gradient weights G_ij, their sums per particle, the reverse weights G_ji and
    the index of each pair's reverse pair (particles without pairs, the reinforcement nodes,
    get none)."""
    p = particles
    G = np.empty((nl.pairs, 3))
    Gsum = np.empty((p.n, 3))
    status = tlsph._gradient_weights(p.X, p.vol, nl.offsets, nl.j, nl.mirror, nl.w0, nl.grad0,
                                     planes, h, correction == "quadratic", G, Gsum)
    empty = nl.counts() == 0
    Gsum[empty] = 0.0
    status[empty] = 0
    if (status == 1).any():
        raise ValueError(f"{int((status == 1).sum())} particles have too few neighbours for a "
                         "gradient (singular correction): refine geometry.spacing")
    reverse = reverse_pairs(nl)
    return G, Gsum, G[reverse], reverse


def assemble(particles, materials, planes, rigid, probes, solver, gravity, lattice, lines=(), bond=None,
             sections=None):
    """Neighbours, gradient weights, material table, reinforcement, contact points and limits
    of ``particles``.

    ``lattice``: (lower corner, counts, steps) of the cell-centred lattice that the first
    particles fill (their faces carry the ``faces`` contact points). ``lines``: reinforcement
    lines (reinforcement.build_members) whose nodes are particles outside the SPH continuum,
    bonded to ``materials[0]`` by the ``bond`` law. ``sections``: name -> reference x of a
    cross-section whose internal forces are recorded (section_cut.SectionCut)."""
    p = particles
    table = MaterialTable.build(materials, p.material, solver["crack_band_factor"] * p.spacing)
    h = solver["smoothing_length_ratio"] * p.spacing
    planes = np.asarray(planes, float)
    offsets = np.nan_to_num(planes)
    full = build_neighbours(p.X, h, planes)
    active = np.ones(p.n, dtype=np.bool_)
    for ln in lines:
        active[np.asarray(ln["nodes"])] = False
    nl = full.restricted(active) if lines else full
    members = None
    if lines:
        def stencil(i):
            sl = slice(full.offsets[i], full.offsets[i + 1])
            keep = active[full.j[sl]]
            return full.j[sl][keep], full.mirror[sl][keep].astype(np.int64), full.w0[sl][keep]
        members = build_members(p.X, lines, h, planes, stencil, bond, materials[0])
    G, Gsum, Grev, reverse = gradient_weights(p, nl, h, offsets, solver["gradient_correction"])
    pair_dX, pair_hg_weight = np.empty((nl.pairs, 3)), np.empty(nl.pairs)
    tlsph._pair_geometry(p.X, nl.offsets, nl.j, nl.mirror, nl.w0, offsets, pair_dX, pair_hg_weight)
    # a penalty contact is a spring of frequency w = sqrt(kappa E / rho) / dx per particle;
    # dt <= 1 / w keeps a factor 2 below its explicit stability limit 2 / w
    E, rho = table.params[:, P_E], table.params[:, P_RHO]
    dt_contact = p.spacing / np.sqrt(solver["contact_stiffness"] * E / rho).max() if rigid else np.inf
    if members is not None:  # bond springs: dt <= 1 / w as for contact
        k = members.transverse_stiffness + members.bond_params[:, BP_K0] * members.perimeter_length
        dt_contact = min(dt_contact, float(np.sqrt(p.mass[members.node] / k).min()))
    pairs = tlsph.Pairs(nl.offsets, nl.j, nl.mirror, offsets, pair_dX, pair_hg_weight, reverse, G, Grev)
    E_contact = np.where(active, table.E, 0.0)  # bar nodes lie inside the concrete
    return Assembly(p, table, h, planes, active, nl, members, pairs, Gsum,
                    contact_points(solver, p, E_contact, lattice, planes), float(dt_contact), list(rigid),
                    dict(probes), solver, np.array(gravity, dtype=float), dict(sections or {}))


def _mirror_mask(point, direction, planes, dx, key):
    """Reflection mask of the planes a bar ending at ``point`` crosses there: the bar goes on
    as its mirror image, joined by a truss element to it (a bar lying in a plane has none)."""
    mask = 0
    for a in range(3):
        if np.isnan(planes[a]) or abs(point[a] - planes[a]) > 1e-9 * dx or abs(direction[a]) < 1e-12:
            continue
        if abs(abs(direction[a]) - 1.0) > 1e-9:
            raise ConfigError(f"config key '{key}' = {point.tolist()}: a bar may end on the symmetry plane "
                              f"{'xyz'[a]} = {planes[a]} only if it is normal to it (direction {direction.tolist()})")
        mask |= 1 << a
    return mask


def box_model(case):
    """The model of a validated box case (schemas/case.schema.yaml): a cubic lattice filling
    the box, embedded bars as nodes after it, walls, spheres, the initial velocity and the
    boxes of prescribed velocity."""
    c = case
    geo = c["geometry"]
    dx = float(geo["spacing"])
    X = box_lattice(geo["lower"], geo["upper"], dx)
    n = X.shape[0]
    mat = c["material"]
    materials, vol, rho, index = [mat], np.full(n, dx ** 3), np.full(n, float(mat["density"])), np.zeros(n)
    planes = np.array([np.nan if c["symmetry"][a] is None else c["symmetry"][a] for a in "xyz"])
    lines = []
    for k, bar in enumerate(c["reinforcement"]):
        start, end = np.array(bar["start"], float), np.array(bar["end"], float)
        pts, ds = line_points(start, end, dx)
        area = bar.get("area", np.pi * bar["diameter"] ** 2 / 4)
        materials.append(check_material(dict(bar["material"]), where=f"reinforcement.{k}.material"))
        direction = (end - start) / np.linalg.norm(end - start)
        lines.append({"nodes": np.arange(len(X), len(X) + len(pts)), "area": area, "diameter": bar["diameter"],
                      "material": k + 1, "segment_length": ds, "direction": direction,
                      "mirror_start": _mirror_mask(start, direction, planes, dx, f"reinforcement.{k}.start"),
                      "mirror_end": _mirror_mask(end, direction, planes, dx, f"reinforcement.{k}.end")})
        X = np.concatenate([X, pts])
        vol = np.concatenate([vol, np.full(len(pts), area * ds)])
        rho = np.concatenate([rho, np.full(len(pts), materials[-1]["density"])])
        index = np.concatenate([index, np.full(len(pts), k + 1)])
    particles = Particles(X, vol, rho, index.astype(np.int32), dx)
    rigid = [RigidPlane(w["name"], w["point"], w["normal"]) for w in c["walls"]]
    rigid += [RigidSphere(b["name"], b["center"], b["radius"], b["mass"], b["velocity"]) for b in c["spheres"]]
    lattice = (geo["lower"], *lattice_cells(geo["lower"], geo["upper"], dx))
    model = assemble(particles, materials, planes, rigid, c["probes"], c["solver"], c["gravity"], lattice,
                     lines, c["bond"])
    particles.v[:] = c["initial_velocity"]
    for box in c["fixed"]:
        inside = np.all((X >= np.array(box["lower"]) - 1e-12) & (X <= np.array(box["upper"]) + 1e-12), axis=1)
        for k, vk in enumerate(box["velocity"]):
            if vk is not None:
                particles.bc_mask[inside, k] = True
                particles.bc_velocity[inside, k] = vk
                particles.v[inside, k] = vk
    return model
