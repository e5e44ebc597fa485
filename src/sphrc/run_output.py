"""The declared output of a drop-weight run: what every run file holds for the study.

``ImpactSimulation.to_dataset`` writes these variables and attributes and checks them before it
returns; ``study.postprocess_run`` checks them before it reads a run, so a file from another
version or a hand-made run fails with the names of what is missing instead of deep inside the
post-processing.
"""

# whole-beam histories over ``time`` carried to the study, with their units
HISTORIES = {
    "midspan_displacement": "m", "impact_force": "N", "support_reaction": "N",
    "striker_displacement": "m", "striker_velocity": "m s-1", "kinetic_energy": "J",
    "internal_energy": "J", "elastic_energy": "J", "plastic_work": "J", "damage_dissipation": "J",
    "viscous_work": "J", "contact_work": "J", "gravity_work": "J", "hourglass_work": "J",
    "bond_work": "J", "energy_error": "J", "max_damage": "1", "max_crack_opening": "m", "open_crack_fraction": "1",
    "midspan_moment": "N m",
}

# histories the measurements are derived from (study.measured_like, the impulse)
MEASURED_FROM = {"midspan_deflection_mid_height": "m", "striker_impulse": "N s"}

# global attributes: name -> meaning
ATTRIBUTES = {
    "drop_energy_J": "kinetic energy of the striker at impact, J",
    "impact_speed_m_s": "striker speed at impact, m/s",
    "striker_mass_kg": "striker mass, kg",
    "particles": "particles in the modelled part",
    "steps": "time steps taken",
    "wall_time_s": "wall-clock time of the time loop, s",
    "pair_interactions": "neighbour pairs per step",
}


class RunOutputError(ValueError):
    """A run file without the declared variables, units or attributes."""


def check_run_output(ds, source="run"):
    """Raise RunOutputError naming every declared variable or attribute that ``ds`` lacks, and
    every history not over ``time`` or with other units."""
    problems = []
    for name, units in {**HISTORIES, **MEASURED_FROM}.items():
        if name not in ds:
            problems.append(f"no variable '{name}'")
        elif ds[name].dims != ("time",):
            problems.append(f"'{name}' has dimensions {ds[name].dims}, not ('time',)")
        elif ds[name].attrs.get("units") != units:
            problems.append(f"'{name}' has units {ds[name].attrs.get('units')!r}, not {units!r}")
    problems += [f"no attribute '{name}' ({meaning})" for name, meaning in ATTRIBUTES.items()
                 if name not in ds.attrs]
    if problems:
        raise RunOutputError(f"{source} is not a run output of this version: " + "; ".join(problems))
