"""The drop-weight test: a specimen model, the striker, the supports and their measurements.

The striker is a rigid body with a rounded tip (a hemisphere, or the spherical cap of a cylinder
of the striker's diameter; radius from the specimen) that starts
``gap`` above the beam's top face at mid-span with v = sqrt(2 g H) downwards (or the measured
``impact_speed``); in a quarter (half) model it carries a quarter (half) of the mass. Under
``displacement_control`` it moves down at a constant speed instead (quasi-static bending). Supports are rigid cylinders along y
under the beam at x = +-span/2 (penalty contact, optional friction); with uplift restraint a
second cylinder touches the top face above each support. Gravity acts on everything.

Every force and energy written to the output is that of the whole beam: the modelled part's
values times 4 (quarter) or 2 (half).
"""

import copy
import os
from pathlib import Path

import numpy as np

from .assembly import assemble
from .config import ConfigError, dump_yaml, load_schema, load_yaml, validate
from .contact import RigidCylinder, RigidSphere
from .particles import Particles, lattice_cells
from .run_output import check_run_output
from .section import rigid_plastic_estimate
from .simulation import Simulation
from .specimen import build_specimen, load_specimen, load_specimen_model, model_box

FACTOR = {"quarter": 4, "half": 2, "full": 1}


PATH_KEYS = ("specimen", "materials", "particles")  # the files an impact case names


def resolve_case_paths(case, case_file):
    """``case`` (a dict read from ``case_file``) with its relative file paths read from the case
    file's directory: each becomes that directory joined with it (normalised)."""
    base = os.path.dirname(str(case_file))
    out = dict(case)
    for key in PATH_KEYS:
        if key in out and not os.path.isabs(str(out[key])):
            out[key] = os.path.normpath(os.path.join(base, str(out[key])))
    return out


def load_impact_case(path_or_dict):
    """Read and validate an impact case; the solver and time sections use the case schema.
    Relative paths in a case file are read from the file's directory (a dict's from the working
    directory)."""
    if isinstance(path_or_dict, dict):
        c = copy.deepcopy(path_or_dict)
    else:
        c = resolve_case_paths(load_yaml(path_or_dict), path_or_dict)
    schema = load_schema("impact")
    case_schema = load_schema("case")
    solver = case_schema["properties"]["solver"]
    for key, value in schema["properties"]["solver"]["x-defaults"].items():  # the impact defaults
        solver["properties"][key]["default"] = value
    schema["properties"]["solver"], schema["properties"]["time"] = solver, case_schema["properties"]["time"]
    validate(c, schema)
    if c["time"]["output_interval"] > c["time"]["end"]:
        raise ConfigError(f"config key 'time.output_interval' = {c['time']['output_interval']} is not "
                          f"allowed: must not exceed time.end = {c['time']['end']}")
    if c["loading"] == "drop" and "drop_height" not in c:
        raise ConfigError("config key 'drop_height' is required with loading: drop")
    for key in PATH_KEYS:
        if key in c and not Path(c[key]).is_file():
            raise ConfigError(f"config key '{key}' = {c[key]!r} is not allowed: no such file (a relative "
                              "path in a case file is read from the case file's directory)")
    return c


def bond_law(materials_file, spec):
    """The validated bond law of a specimen: the materials file's ``bond``, or the entry of its
    ``bond_laws`` that the specimen names in ``bond``."""
    law = materials_file.get("bond", {})
    if "bond" in spec:
        laws = materials_file.get("bond_laws", {})
        if spec["bond"] not in laws:
            raise ConfigError(f"specimen key 'bond' = {spec['bond']!r} is not allowed: the materials file's "
                              f"bond_laws has {sorted(laws)}")
        law = laws[spec["bond"]]
    return validate(dict(law), load_schema("case")["properties"]["bond"])


def impact_speed(case):
    """Striker speed at impact of a validated case: ``impact_speed`` if given (a measured
    value), else sqrt(2 |g| H) (loading: drop), else the displacement-control speed."""
    if case["loading"] != "drop":
        return float(case["loading_velocity"])
    if "impact_speed" in case:
        return float(case["impact_speed"])
    return float(np.sqrt(2 * np.linalg.norm(case["gravity"]) * case["drop_height"]))


class ImpactSimulation(Simulation):
    """A drop-weight run built from an impact case (schemas/impact.schema.yaml)."""

    def __init__(self, case):
        c = load_impact_case(case)
        self.spec = spec = load_specimen(c["specimen"])
        materials = load_yaml(c["materials"])["materials"]
        if not c["rate_effects"]:  # a quasi-static test
            off = {"concrete": {"compression": False, "tension": False}, "steel": {"yield": False}}
            materials = {k: {**m, "rate_effects": off[m["model"]]} if m.get("model") in off else m
                         for k, m in materials.items()}
        dx = c["spacing"]
        if "particles" in c:
            self.model = model = load_specimen_model(c["particles"], spec, materials, dx, c["model"],
                                                     c["solver"]["smoothing_length_ratio"])
        else:
            self.model = model = build_specimen(spec, materials, dx, c["model"],
                                                c["solver"]["smoothing_length_ratio"])
        self.factor = FACTOR[c["model"]]
        particles = Particles(model.X, model.vol, model.rho0, model.material, dx)
        d, span = spec["depth"], spec["span"]
        st, sup = spec["striker"], spec["supports"]
        drop = c["loading"] == "drop"
        self.impact_speed = impact_speed(c)
        # the top particles (centres at d - dx/2, radius dx/2) touch the tip at R + dx/2
        tip = [0.0, 0.0, d + st["tip_radius"] + c["gap"]]
        rigid = [RigidSphere("striker", tip, st["tip_radius"], st["mass"] / self.factor,
                             [0.0, 0.0, -self.impact_speed], kinematic=not drop,
                             rim=st.get("diameter", 2 * st["tip_radius"]) / 2)]
        xs = [span / 2] if c["model"] != "full" else [-span / 2, span / 2]
        hold_downs = []
        for k, x in enumerate(xs):
            rigid.append(RigidCylinder(f"support-{k}", [x, 0.0, -sup["radius"]], [0, 1, 0],
                                       sup["radius"], sup["friction"]))
            if sup["uplift_restraint"]:
                hold_downs.append(RigidCylinder(f"hold-down-{k}", [x, 0.0, d + sup["radius"]], [0, 1, 0],
                                                sup["radius"], sup["friction"]))
                rigid.append(hold_downs[-1])
        probes = {"midspan_bottom": [0.0, 0.0, 0.0], "midspan_top": [0.0, 0.0, d],
                  "midspan_mid_height": [0.0, 0.0, d / 2], "support_mid_height": [span / 2, 0.0, d / 2]}
        bond = bond_law(load_yaml(c["materials"]), spec)
        # what the run used: the materials with every default filled in, and the bond law
        self.materials_config = dump_yaml({"materials": dict(zip(model.material_names, model.materials)),
                                           "bond": bond})
        lo, hi = model_box(spec, c["model"])
        assembly = assemble(particles, model.materials, model.planes, rigid, probes, c["solver"], c["gravity"],
                            (lo, *lattice_cells(lo, hi, dx)), model.reinforcement_lines(), bond,
                            sections={"midspan": 0.0, "quarter_span": span / 4})
        faces = c["solver"]["contact_surface"] == "faces"
        for body in rigid:  # rest every body on the discrete surface (see _place)
            _place(body, assembly.contact.X, assembly.contact.radius, c["gap"] if body.moving else 0.0,
                   play=faces and body in hold_downs)
        super().__init__(c, assembly)
        inelastic = [m["model"] for m in model.materials] == ["concrete"] + ["steel"] * (len(model.materials) - 1)
        self.estimate = (rigid_plastic_estimate(spec, materials, c.get("drop_height", 0.0), float(np.linalg.norm(c["gravity"])))
                         if inelastic else None)
        self.snapshot_times = sorted(c["snapshots"])
        self.snapshots = []

    def step(self):
        super().step()
        while self.snapshot_times and self.time >= self.snapshot_times[0]:
            self.snapshot_times.pop(0)
            self.snapshots.append((self.time, self.particle_fields()))

    def checkpoint_state(self):
        """The run's state (Simulation.checkpoint_state) and the snapshots taken so far."""
        out = super().checkpoint_state()
        out["snapshot_times_left"] = np.array(self.snapshot_times, dtype=float)
        out["snapshot_time"] = np.array([t for t, _ in self.snapshots], dtype=float)
        for name in self.snapshots[0][1] if self.snapshots else ():
            out[f"snapshot_{name}"] = np.stack([f[name][1] for _, f in self.snapshots])
        return out

    def restore_state(self, data):
        super().restore_state(data)
        self.snapshot_times = data["snapshot_times_left"].tolist()
        fields = self.particle_fields()  # names, dimensions and attributes
        self.snapshots = [(float(t), {name: (dims, data[f"snapshot_{name}"][k], attrs)
                                      for name, (dims, _, attrs) in fields.items()})
                          for k, t in enumerate(data["snapshot_time"])]

    def to_dataset(self):
        """Histories (whole-beam forces and energies), derived measurements, end-of-run and
        snapshot particle fields."""
        ds = self.history.to_dataset(self.particle_fields(), scale=self.factor)
        striker = ds.wall_force.sel(wall="striker")
        ds["impact_force"] = (-striker.sel(component="z")).assign_attrs(
            units="N", long_name="contact force between striker and beam (whole beam)")
        ds["striker_impulse"] = (-ds.wall_impulse.sel(wall="striker", component="z")).assign_attrs(
            units="N s", long_name="time integral of the contact force on the striker since the start (whole beam, upwards)")
        supports = [w for w in ds.wall.values if str(w).startswith(("support", "hold-down"))]
        ds["support_reaction"] = ds.wall_force.sel(wall=supports, component="z").sum("wall").assign_attrs(
            units="N", long_name="vertical reaction of all supports (whole beam, upwards positive)")
        ds["midspan_displacement"] = (-ds.probe_displacement.sel(probe="midspan_bottom", component="z")).assign_attrs(
            units="m", long_name="mid-span deflection of the bottom face (downwards positive)")
        dz = ds.probe_displacement.sel(component="z")
        ds["midspan_deflection_mid_height"] = (dz.sel(probe="support_mid_height") - dz.sel(probe="midspan_mid_height")).assign_attrs(
            units="m", long_name="mid-span deflection at mid-height relative to the mid-height point above the support "
                                 "(as measured by DIC; downwards positive)")
        ds["striker_displacement"] = (-ds.rigid_displacement.sel(wall="striker", component="z")).assign_attrs(
            units="m", long_name="striker displacement (downwards positive)")
        ds["striker_velocity"] = (-ds.rigid_velocity.sel(wall="striker", component="z")).assign_attrs(
            units="m s-1", long_name="striker velocity (downwards positive)")
        ds["midspan_moment"] = ds.section_bending_moment.sel(section="midspan", drop=True).assign_attrs(
            units="N m", long_name="bending moment at mid-span from the stresses of the particle layer next to it "
                                   "and the bars crossing it (whole section, sagging positive)")
        ds["elastic_energy"] = (ds.internal_energy - ds.plastic_work - ds.damage_dissipation).assign_attrs(
            units="J", long_name="recoverable strain energy: internal energy less plastic work and damage dissipation")
        if self.snapshots:
            times = [t for t, _ in self.snapshots]
            for name, (dims, _, attrs) in self.snapshots[0][1].items():
                stack = np.stack([f[name][1] for _, f in self.snapshots])
                ds[f"snapshot_{name}"] = (("snapshot",) + ((dims,) if isinstance(dims, str) else tuple(dims)),
                                          stack, attrs)
            ds = ds.assign_coords(snapshot=("snapshot", np.array(times), {"units": "s", "long_name": "snapshot time"}))
        ds.attrs["peak_midspan_displacement_m"] = float(ds.midspan_displacement.max())
        e = self.estimate
        if e is None:
            ds.attrs["section_analysis"] = "not applicable: the materials are not concrete and steel"
        else:
            ds.attrs.update(section_cracking_moment_Nm=e["M_cr"], section_yield_moment_Nm=e["M_y"],
                            section_plastic_moment_Nm=e["M_u"], static_collapse_load_N=e["P_collapse"],
                            rigid_plastic_deflection_m=e["rigid_plastic_deflection"])
        ds.attrs.update(particles=self.particles.n, steps=self.step_count, wall_time_s=round(self.wall_time, 3),
                        pair_interactions=self.nl.pairs)
        ds.attrs.update(specimen=self.spec["name"], model=self.case["model"], loading=self.case["loading"],
                        drop_height_m=self.case.get("drop_height", 0.0),
                        impact_speed_m_s=self.impact_speed, whole_beam_factor=self.factor,
                        spacing_m=self.case["spacing"],
                        drop_energy_J=0.5 * self.spec["striker"]["mass"] * self.impact_speed ** 2,
                        striker_mass_kg=float(self.spec["striker"]["mass"]),
                        specimen_config=str(self.spec), materials_config=self.materials_config)
        check_run_output(ds, f"the run of {self.case.get('name', self.spec['name'])}")
        return ds


def _place(body, X, rp, clearance, play=False):
    """Shift a rigid sphere or cylinder along z until its smallest distance to the contact
    points X (spheres of radius rp) is ``clearance``. Particles sit half a spacing off the
    symmetry lines, so a body placed by the continuum geometry would leave a gap of up to
    dx^2 / (8 (R + rp)) to the nearest particles (2 mm for a 25 mm roller at dx = 25 mm).

    A roller touching the nearest points a off its line has its crest g = R + rp -
    sqrt((R + rp)^2 - a^2) inside the discrete face (0.2 mm for face points, a = dx/8, at
    dx = 25 mm), a bump the beam rises over as its face slides across the roller. With
    ``play`` (a hold-down roller on face points) the body keeps 2 g from the nearest points,
    its crest g beyond the face: a point riding over the support's crest then just reaches
    the hold-down's. Without it the two rollers squeezed the sliding beam end (in the
    quasi-static bending test the hold-down pressed with 1.5 times the load)."""
    p = body.center if hasattr(body, "center") else body.point
    d = X - p
    if hasattr(body, "axis"):
        d -= np.outer(d @ body.axis, body.axis)
    lateral = np.hypot(d[:, 0], d[:, 1]) if not hasattr(body, "axis") else np.abs(d[:, 0])
    if play:
        a = lateral[lateral < body.radius + rp].min()
        clearance += 2 * (body.radius + rp - np.sqrt((body.radius + rp) ** 2 - a ** 2))
    reach = body.radius + rp + clearance
    near = lateral < reach
    # the z at which each near particle is exactly ``reach`` away; above (below) the beam
    offset = np.sqrt(reach ** 2 - lateral[near] ** 2)
    above = p[2] > X[near, 2].mean()
    z = (X[near, 2] + offset).max() if above else (X[near, 2] - offset).min()
    if hasattr(body, "center"):
        body.center[2] = z
        body.start = body.center.copy()
    else:
        body.point[2] = z
