"""Two-degree-of-freedom model of a drop-weight test: the weight and the beam's equivalent mass
joined by a local contact spring (Biggs 1964, ch. 5; the model of Fujikake et al. 2009 and of
the Chalmers 2018 thesis, see docs/reduced-model.md).

* Mass 1: the striker, mass m (whole weight, mass factor 1).
* Mass 2: the beam, K_LM rho A L with the load-mass factor of a simply supported beam under a
  mid-span point load (Biggs Table 5.1: K_LM = 0.49 elastic, 0.33 plastic; ``mass_factor``).
* Beam spring: elastic-perfectly-plastic. Stiffness 48 EI / L^3 with EI = M_y / kappa_y, the
  secant to first yield of the section analysis (section.py); resistance 4 M_u / L less the
  self-weight's equivalent mid-span load w L / 2. Optionally raised by the steel DIF at the bar
  strain rate eps' = 4 (d - c) u2' / (L l_p), plastic hinge length l_p = d (an assumption).
* Contact spring: Hertz, F = 4/3 E* sqrt(R) delta^1.5 (sphere of the tip radius R on a flat
  half-space, E* from both materials), until the mean pressure reaches the crushing pressure
  p_c = factor f_c (EC2 6.7(2) limits the bearing stress to 3 f_cd); then F = p_c pi R delta
  (mean pressure held at p_c over the Hertz contact area pi R delta) until the contact radius
  reaches the striker's radius; then a plateau p_c pi r^2. Unloading stiffness 2 E* a at the
  largest contact radius a reached (Sneddon's flat punch).
"""

from dataclasses import dataclass

import numpy as np
import xarray as xr

from .config import ConfigError, load_schema, load_yaml, validate
from .reduced_kernel import (IMPULSE, PEAK, PEAK_FORCE, RESIDUAL, STEPS, TIME_TO_PEAK, END_TIME,
                             _run, _sweep)

BIGGS_MASS_FACTOR = {"elastic": 0.49, "plastic": 0.33}


@dataclass
class Spring:
    """A backbone (displacement m, force N, both starting at 0) and the unloading stiffness
    (N/m), one per backbone point (the contact's, against the largest indentation) or one for
    all (the beam's elastic stiffness)."""
    displacement: np.ndarray
    force: np.ndarray
    unloading: np.ndarray

    @classmethod
    def bilinear(cls, stiffness, resistance):
        """Elastic up to ``resistance``, then a plateau; unloading with ``stiffness``."""
        return cls(np.array([0.0, resistance / stiffness]), np.array([0.0, resistance]),
                   np.array([stiffness, stiffness], float))

    @property
    def max_stiffness(self):
        slopes = np.diff(self.force) / np.diff(self.displacement)
        return float(max(self.unloading.max(), slopes.max()))


@dataclass
class TwoDOF:
    """The weight (m1, kg) on the beam (equivalent mass m2, kg) through ``contact``, the beam on
    ``beam`` (its unloading[0] is the elastic stiffness). ``gravity`` acts on the weight only;
    ``rate_per_velocity`` (1/m) turns the beam velocity into a bar strain rate for the steel DIF
    of yield strength ``fy`` (0: no rate effect)."""
    m1: float
    m2: float
    contact: Spring
    beam: Spring
    gravity: float = 0.0
    rate_per_velocity: float = 0.0
    fy: float = 0.0
    span: float = 1.0

    def time_step(self, m1=None, fraction=0.1):
        """``fraction`` of the central-difference limit 2 / omega_max, omega_max^2 bounded by
        k_c (1/m1 + 1/m2) + k_b / m2."""
        m1 = self.m1 if m1 is None else m1
        w2 = self.contact.max_stiffness * (1 / m1 + 1 / self.m2) + self.beam.max_stiffness / self.m2
        return fraction * 2.0 / np.sqrt(w2)

    def _args(self):
        c, b = self.contact, self.beam
        return (self.m2, self.gravity, c.displacement, c.force, c.unloading, b.displacement, b.force,
                float(b.unloading[0]), self.rate_per_velocity, self.fy)


def hertz_crushing_contact(tip_radius, striker_radius, E_beam, nu_beam, E_striker, nu_striker,
                           crushing_pressure, points=24):
    """The contact spring of the module docstring as a tabulated backbone."""
    E_star = 1.0 / ((1 - nu_beam ** 2) / E_beam + (1 - nu_striker ** 2) / E_striker)
    R, p = tip_radius, crushing_pressure
    d_crush = R * (3 * np.pi * p / (4 * E_star)) ** 2
    d_full = min(striker_radius, tip_radius) ** 2 / R
    if d_crush >= d_full:
        raise ConfigError("the Hertz contact reaches the striker's radius before it crushes: "
                          "crushing_pressure_factor too high for this tip")
    hertz = np.geomspace(d_crush * 1e-3, d_crush, points)
    # the plateau F = p pi R d is linear, but its unloading stiffness grows as sqrt(d): tabulated
    # on the same geometric grid, so that interpolating it errs by 0.2 % (one segment: 2-fold)
    plateau = np.geomspace(d_crush, d_full, points)[1:]
    d = np.concatenate([[0.0], hertz, plateau])
    f = np.concatenate([[0.0], 4 / 3 * E_star * np.sqrt(R) * hertz ** 1.5, p * np.pi * R * plateau])
    k = 2 * E_star * np.sqrt(R * np.maximum(d, hertz[0]))
    return Spring(d, f, k)


def solve(model, v0, record_interval=None, t_max=0.5, fraction=0.1):
    """Integrate one drop at impact speed ``v0``; returns (measurements dict, history array
    with columns t, u1, u2, v1, v2, F_c, R, or None)."""
    dt = model.time_step(fraction=fraction)
    every = max(1, int(round(record_interval / dt))) if record_interval else 1
    rows = int(t_max / (every * dt)) + 2 if record_interval else 0
    hist = np.zeros((rows, 7))
    out = _run(model.m1, v0, *model._args(), dt, t_max, hist, every)
    n = min(rows, int(out[STEPS]) // every + 1)
    return _measurements(out, dt), (hist[:n] if record_interval else None)


COLUMNS = {"peak_midspan_displacement": PEAK, "time_to_peak_displacement": TIME_TO_PEAK,
           "residual_midspan_displacement": RESIDUAL, "peak_impact_force": PEAK_FORCE, "impact_impulse": IMPULSE}


def _measurements(out, dt):
    return {**{name: out[col] for name, col in COLUMNS.items()}, "end_time": out[END_TIME],
            "steps": int(out[STEPS]), "time_step": dt}


def sweep(model, masses, speeds, t_max=0.5, fraction=0.1):
    """Measurements over (mass, speed) pairs (equal-shaped arrays), in parallel: a dict of
    arrays of that shape."""
    m1 = np.ascontiguousarray(np.broadcast_to(masses, np.broadcast(masses, speeds).shape), float).ravel()
    v0 = np.ascontiguousarray(np.broadcast_to(speeds, np.broadcast(masses, speeds).shape), float).ravel()
    dt = np.array([model.time_step(m, fraction) for m in np.unique(m1)])[np.searchsorted(np.unique(m1), m1)]
    out = _sweep(m1, v0, *model._args(), dt, t_max)
    shape = np.broadcast(masses, speeds).shape
    return {name: out[:, col].reshape(shape) for name, col in COLUMNS.items()}


# --- the model of a specimen ----------------------------------------------------------------
def load_options(options):
    """The reduced-model options with defaults (schemas/reduced.schema.yaml)."""
    return validate(dict(options or {}), load_schema("reduced"))


def specimen_model(spec, materials, options, gravity):
    """The 2DOF model of a validated specimen with its materials (resources/materials.yaml),
    ``gravity`` |g| in m/s^2. Returns (TwoDOF, dict of the derived inputs with units in the key
    names)."""
    from .config import check_material
    from .section import specimen_section

    opt = load_options(options)
    conc = check_material(dict(materials[spec["concrete"]]))
    section = specimen_section(spec, materials)
    cap = section.capacities(span=spec["span"])
    L, d = spec["span"], spec["depth"]
    EI = cap["M_y"] / cap["kappa_y"]
    k_beam = 48 * EI / L ** 3
    weight = conc["density"] * spec["width"] * d * gravity
    R_beam = 4 * cap["M_u"] / L - weight * L / 2
    factor = opt["mass_factor"]
    K_LM = BIGGS_MASS_FACTOR[factor] if isinstance(factor, str) else float(factor)
    m2 = K_LM * conc["density"] * spec["width"] * d * L
    st = spec["striker"]
    p_c = opt["crushing_pressure_factor"] * conc["compressive_strength"]
    contact = hertz_crushing_contact(st["tip_radius"], st.get("diameter", 2 * st["tip_radius"]) / 2,
                                     conc["youngs_modulus"], conc["poisson_ratio"],
                                     opt["striker_modulus"], opt["striker_poisson_ratio"], p_c)
    bottom = max(section.layers, key=lambda layer: layer.depth)
    rate, fy = 0.0, bottom.fy
    if opt["strain_rate_effect"]:
        _, eps_top = section.moment(cap["kappa_y"])
        c = -eps_top / cap["kappa_y"]  # neutral-axis depth at first yield
        rate = 4 * (bottom.depth - c) / (L * d)
    model = TwoDOF(float(st["mass"]), m2, contact, Spring.bilinear(k_beam, R_beam),
                   gravity if opt["gravity"] else 0.0, rate, fy, L)
    derived = {"beam_equivalent_mass_kg": m2, "load_mass_factor": K_LM, "beam_stiffness_N_m": k_beam,
               "beam_resistance_N": R_beam, "yield_moment_Nm": cap["M_y"], "plastic_moment_Nm": cap["M_u"],
               "flexural_rigidity_Nm2": EI, "crushing_pressure_Pa": p_c,
               "contact_plateau_force_N": float(contact.force[-1]), "bar_strain_rate_per_velocity_1_m": rate}
    return model, derived


def case_model(case):
    """(TwoDOF, impact speed m/s, derived inputs, options) of an impact case (the one an SPH run
    reads: specimen, materials, drop_height, gravity, and its optional ``reduced`` options)."""
    from .impact import impact_speed, load_impact_case
    from .specimen import load_specimen

    c = load_impact_case(case)
    if c["loading"] != "drop":
        raise ConfigError(f"config key 'loading' = {c['loading']!r} is not allowed for the 2DOF model: "
                          "only drop")
    spec = load_specimen(c["specimen"])
    g = float(np.linalg.norm(c["gravity"]))
    opt = load_options(c.get("reduced"))
    model, derived = specimen_model(spec, load_yaml(c["materials"])["materials"], opt, g)
    return model, impact_speed(c), derived, opt


def run_case(case):
    """The 2DOF run of an impact case as a Dataset: histories of the weight and the beam, the
    measurements an SPH run gives (study.postprocess_run names), the derived inputs as attributes."""
    model, v0, derived, opt = case_model(case)
    res, hist = solve(model, v0, opt["output_interval"], opt["max_time"], opt["time_step_fraction"])
    if res["end_time"] >= opt["max_time"]:
        raise ConfigError(f"config key 'reduced.max_time' = {opt['max_time']} is too short: the beam had not "
                          "rebounded by then")
    return to_dataset(res, hist, model, v0, derived)


def to_dataset(res, hist, model, v0, derived):
    t = hist[:, 0]
    names = [("striker_displacement", 1, "m", "displacement of the weight (downwards positive)"),
             ("midspan_displacement", 2, "m", "mid-span deflection, the beam's degree of freedom"),
             ("striker_velocity", 3, "m s-1", "velocity of the weight (downwards positive)"),
             ("beam_velocity", 4, "m s-1", "mid-span velocity"),
             ("impact_force", 5, "N", "contact force between weight and beam"),
             ("beam_resistance", 6, "N", "resistance of the beam spring")]
    data = {n: ("time", hist[:, col], {"units": u, "long_name": ln}) for n, col, u, ln in names}
    scalars = {"peak_midspan_displacement": ("m", "largest mid-span deflection"),
               "time_to_peak_displacement": ("s", "time of the largest mid-span deflection"),
               "residual_midspan_displacement": ("m", "plastic offset of the beam spring after the weight has left "
                                                      "(the centre of the free vibration)"),
               "peak_impact_force": ("N", "largest contact force"),
               "impact_impulse": ("N s", "time integral of the contact force")}
    for name, (units, long_name) in scalars.items():
        data[name] = ((), float(res[name]), {"units": units, "long_name": long_name})
    data["support_rotation"] = ((), float(np.degrees(np.arctan(2 * res["peak_midspan_displacement"] / model.span))),
                                {"units": "degree", "long_name": "support rotation at the peak, atan(2 u / L)"})
    data["impact_speed"] = ((), v0, {"units": "m s-1", "long_name": "speed of the weight at impact"})
    data["drop_energy"] = ((), 0.5 * model.m1 * v0 ** 2, {"units": "J", "long_name": "kinetic energy at impact"})
    coords = {"time": ("time", t, {"units": "s", "long_name": "time from first contact", "standard_name": "time"})}
    attrs = {"model": "2DOF (weight + equivalent beam mass, Biggs 1964)", "striker_mass_kg": model.m1,
             "time_step_s": res["time_step"], "steps": res["steps"], **derived}
    return xr.Dataset(data, coords=coords, attrs=attrs)


MEASUREMENTS = ("peak_midspan_displacement", "time_to_peak_displacement", "residual_midspan_displacement",
                "peak_impact_force", "impact_impulse", "support_rotation", "impact_speed", "drop_energy")


def aggregate(runs):
    """The measurements of 2DOF runs (run_case Datasets with ``specimen`` and ``drop_height_m``
    attributes) over (specimen, drop_height)."""
    parts = [ds[list(MEASUREMENTS)].expand_dims(specimen=[str(ds.attrs["specimen"])],
                                               drop_height=[float(ds.attrs["drop_height_m"])]) for ds in runs]
    out = xr.combine_by_coords(parts, combine_attrs="drop")
    out = out.reindex(specimen=list(dict.fromkeys(str(ds.attrs["specimen"]) for ds in runs)))  # study order
    out.specimen.attrs.update(long_name="specimen")
    out.drop_height.attrs.update(units="m", long_name="drop height of the striker")
    return out


def design_sweep(spec, materials, options, mass_range, speed_range, points, gravity):
    """2DOF measurements of a specimen over drop mass (``mass_range`` x its striker mass) x
    impact speed, on a points[0] x points[1] grid, as a Dataset; ``gravity`` |g| in m/s^2 (a
    drop case's, or config.standard_gravity())."""
    model, derived = specimen_model(spec, materials, options, gravity)
    opt = load_options(options)
    masses = np.linspace(*mass_range, points[0]) * model.m1
    speeds = np.linspace(*speed_range, points[1])
    M, V = np.meshgrid(masses, speeds, indexing="ij")
    out = sweep(model, M, V, opt["max_time"], opt["time_step_fraction"])
    units = {"peak_midspan_displacement": ("m", "largest mid-span deflection"),
             "time_to_peak_displacement": ("s", "time of the largest mid-span deflection"),
             "residual_midspan_displacement": ("m", "residual mid-span deflection"),
             "peak_impact_force": ("N", "largest contact force"), "impact_impulse": ("N s", "contact impulse")}
    data = {n: (("drop_mass", "impact_speed"), out[n], {"units": u, "long_name": ln}) for n, (u, ln) in units.items()}
    data["support_rotation"] = (("drop_mass", "impact_speed"),
                                np.degrees(np.arctan(2 * out["peak_midspan_displacement"] / model.span)),
                                {"units": "degree", "long_name": "support rotation at the peak, atan(2 u / L)"})
    coords = {"drop_mass": ("drop_mass", masses, {"units": "kg", "long_name": "drop mass"}),
              "impact_speed": ("impact_speed", speeds, {"units": "m s-1", "long_name": "impact speed"})}
    return xr.Dataset(data, coords=coords, attrs={"specimen": spec["name"], "striker_mass_kg": float(spec["striker"]["mass"]),
                                                  **derived})
