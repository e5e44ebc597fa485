"""Recorded time histories of a run, and their conversion to a CF-annotated xarray Dataset."""

import numpy as np
import xarray as xr

# name: (units, long_name)
SCALARS = {
    "step": ("1", "time step number"),
    "dt": ("s", "time step size"),
    "kinetic_energy": ("J", "kinetic energy"),
    "internal_energy": ("J", "work done by the stress (elastic energy plus dissipation)"),
    "hourglass_work": ("J", "work done by the hourglass-control forces"),
    "viscous_work": ("J", "work done by the artificial-viscosity forces"),
    "contact_work": ("J", "work done by the contact forces"),
    "gravity_work": ("J", "work done by gravity"),
    "boundary_work": ("J", "work done by the reactions holding prescribed velocities"),
    "bond_work": ("J", "work done by the bond forces between reinforcement and concrete"),
    "energy_error": ("J", "energy balance error: E_kin + E_int - sum of work - E_kin(0)"),
    "min_pair_distance": ("m", "smallest distance between neighbouring particles"),
    "max_speed": ("m s-1", "largest particle speed"),
    "min_jacobian": ("1", "smallest determinant of the deformation gradient"),
    "plastic_work": ("J", "plastic work of all particles"),
    "damage_dissipation": ("J", "energy dissipated by tensile damage"),
    "friction_dissipation": ("J", "work of friction on closed cracks (included in plastic_work)"),
    "max_damage": ("1", "largest damage of any particle along any crack normal"),
    "max_crack_opening": ("m", "largest crack opening reached, crack band x crack strain"),
    "open_crack_fraction": ("1", "volume share of the concrete with a stress-free crack (damage 1)"),
    "max_equivalent_plastic_strain": ("1", "largest equivalent plastic strain (steel)"),
    "min_volumetric_plastic_strain": ("1", "most negative volumetric plastic strain (compaction)"),
    "max_bar_strain": ("1", "largest axial strain of any reinforcement element"),
    "bar_strain_jump": ("1", "largest axial-strain difference between neighbouring elements of one bar"),
    "unconverged_returns": ("1", "particle-steps whose return of a cracked concrete particle ended off its "
                                 "yield surfaces (cumulative)"),
    "max_principal_stress": ("Pa", "largest principal stress of any particle (tension positive)"),
    "min_principal_stress": ("Pa", "smallest principal stress of any particle (tension positive)"),
}

# the three internal forces of a section cut (section_cut.SectionCut.forces): name, units, long_name
SECTION_FORCES = (
    ("section_axial_force", "N", "axial force at the section cut, sum of sigma_xx dA (whole section, tension positive)"),
    ("section_shear_force", "N", "shear force at the section cut, sum of sigma_xz dA (whole section)"),
    ("section_bending_moment", "N m", "bending moment at the section cut about its current centroid "
                                      "(whole section, sagging positive: bottom fibre in tension)"),
)


class History:
    """Samples appended during a run; ``to_dataset`` turns them into an xarray Dataset."""

    def __init__(self, probe_names, wall_names, sections=None):
        self.probe_names = list(probe_names)
        self.wall_names = list(wall_names)
        self.sections = dict(sections or {})  # section cut name: its reference x, m
        self.time = []
        self.scalars = {k: [] for k in SCALARS}
        self.probe_displacement = []
        self.probe_velocity = []
        self.wall_force = []
        self.wall_impulse = []
        self.rigid_displacement = []
        self.rigid_velocity = []
        self.section_force = []

    @property
    def section_names(self):
        return list(self.sections)

    def append(self, time, scalars, probe_displacement, probe_velocity, wall_force, wall_impulse,
               rigid_displacement, rigid_velocity, section_force=()):
        self.time.append(time)
        for k in SCALARS:
            self.scalars[k].append(scalars[k])
        self.probe_displacement.append(np.array(probe_displacement, dtype=float).reshape(-1, 3))
        self.probe_velocity.append(np.array(probe_velocity, dtype=float).reshape(-1, 3))
        self.wall_force.append(np.array(wall_force, dtype=float).reshape(-1, 3))
        self.wall_impulse.append(np.array(wall_impulse, dtype=float).reshape(-1, 3))
        self.rigid_displacement.append(np.array(rigid_displacement, dtype=float).reshape(-1, 3))
        self.rigid_velocity.append(np.array(rigid_velocity, dtype=float).reshape(-1, 3))
        self.section_force.append(np.array(section_force, dtype=float).reshape(-1, 3))

    def to_dataset(self, fields=None, scale=1.0):
        """The histories as a Dataset; ``fields`` (name -> (dims, array, attrs)) adds
        per-particle fields on the dimension ``particle``. Energies (J), forces (N) and
        impulses are multiplied by ``scale`` (4 turns a quarter model into the whole beam)."""
        n = len(self.time)
        coords = {
            "time": ("time", np.array(self.time), {"units": "s", "long_name": "simulated time",
                                                   "standard_name": "time"}),
            "component": ("component", np.array(["x", "y", "z"]), {"long_name": "vector component"}),
            "probe": ("probe", np.array(self.probe_names, dtype=str), {"long_name": "probe name"}),
            "wall": ("wall", np.array(self.wall_names, dtype=str), {"long_name": "rigid body name"}),
        }
        data = {}
        for k, (units, long_name) in SCALARS.items():
            data[k] = ("time", np.array(self.scalars[k]), {"units": units, "long_name": long_name})

        def stack(rows, m):
            return np.stack(rows) if rows else np.zeros((n, m, 3))

        np_, nw = len(self.probe_names), len(self.wall_names)
        data["probe_displacement"] = (("time", "probe", "component"), stack(self.probe_displacement, np_),
                                      {"units": "m", "long_name": "displacement of the particle nearest the probe"})
        data["probe_velocity"] = (("time", "probe", "component"), stack(self.probe_velocity, np_),
                                  {"units": "m s-1", "long_name": "velocity of the particle nearest the probe"})
        data["wall_force"] = (("time", "wall", "component"), stack(self.wall_force, nw),
                              {"units": "N", "long_name": "force exerted by the rigid body on the particles"})
        data["wall_impulse"] = (("time", "wall", "component"), stack(self.wall_impulse, nw),
                                {"units": "N s", "long_name": "time integral of the wall force since t = 0"})
        data["rigid_displacement"] = (("time", "wall", "component"), stack(self.rigid_displacement, nw),
                                      {"units": "m", "long_name": "displacement of the rigid body (0 if fixed)"})
        data["rigid_velocity"] = (("time", "wall", "component"), stack(self.rigid_velocity, nw),
                                  {"units": "m s-1", "long_name": "velocity of the rigid body"})
        if scale != 1.0:
            for name, (dims, values, attrs) in list(data.items()):
                if attrs["units"] in ("J", "N", "N s"):
                    data[name] = (dims, values * scale, attrs)
        if self.section_names:  # whole-section values already: not scaled
            coords["section"] = ("section", np.array(self.section_names, dtype=str), {"long_name": "section cut name"})
            coords["section_x"] = ("section", np.array(list(self.sections.values()), dtype=float),
                                   {"units": "m", "long_name": "reference x of the section cut (its particle layer)"})
            sf = stack(self.section_force, len(self.section_names))
            for k, (name, units, long_name) in enumerate(SECTION_FORCES):
                data[name] = (("time", "section"), sf[:, :, k], {"units": units, "long_name": long_name})
        if fields:
            data.update(fields)
        return xr.Dataset(data, coords=coords)
