"""Loading and validating configuration against JSON schemas (with defaults filled in).

Every error names the key (dotted path), the offending value and what is allowed, and is
raised before any computation starts.
"""

import difflib
import re
from importlib.resources import files

import jsonschema
import numpy as np
import yaml


class ConfigError(ValueError):
    """An invalid configuration value."""


class _Loader(yaml.SafeLoader):
    """Safe YAML loader that reads YAML 1.2 floats such as ``2.0e11`` as numbers (PyYAML's
    YAML 1.1 resolver would read them as strings)."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
                  |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
                  |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
                  |[-+]?\.(?:inf|Inf|INF)
                  |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."))


def load_yaml(path):
    """Read a YAML file with the YAML 1.2 float rules."""
    with open(path) as fh:
        return yaml.load(fh, Loader=_Loader) or {}


def _with_defaults(cls):
    validate_props = cls.VALIDATORS["properties"]

    def set_defaults(validator, properties, instance, schema):
        if isinstance(instance, dict):
            for key, sub in properties.items():
                if "default" in sub and key not in instance:
                    instance[key] = _copy(sub["default"])
        yield from validate_props(validator, properties, instance, schema)

    return jsonschema.validators.extend(cls, {"properties": set_defaults})


def _copy(value):
    """Deep copy as plain Python types (numpy scalars and arrays, tuples become float/list)."""
    if isinstance(value, dict):
        return {str(k): _copy(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_copy(v) for v in value]
    if isinstance(value, np.generic):
        return value.item()
    return value


def dump_yaml(value):
    """YAML text of a config value, numpy scalars and arrays written as plain numbers and lists."""
    return yaml.safe_dump(_copy(value), sort_keys=False)


_Validator = _with_defaults(jsonschema.Draft202012Validator)


def load_schema(name):
    """A schema shipped in ``sphrc/schemas``."""
    return yaml.safe_load(files("sphrc").joinpath("schemas", f"{name}.schema.yaml").read_text())


def schema_default(name, path):
    """The default of the key at dotted ``path`` in the shipped schema ``name``: code reads
    defaults from the schemas, so they live in one place."""
    node = load_schema(name)
    for part in path.split("."):
        node = node["properties"][part]
    return node["default"]


def standard_gravity():
    """|g| of the impact schema's default gravity vector, m/s^2: for what has no case of its own
    (a design chart over masses and speeds)."""
    return float(np.linalg.norm(schema_default("impact", "gravity")))


def _describe(err):
    key = ".".join(str(p) for p in err.absolute_path) or "<top level>"
    desc = err.schema.get("description", "")
    if err.validator == "additionalProperties":
        allowed = sorted(err.schema.get("properties", {}))
        extra = sorted(set(err.instance) - set(allowed))
        where = f"'{key}'" if err.absolute_path else "the top level"
        hints = [f"{k!r}: did you mean {close[0]!r}?" for k in extra
                 if (close := difflib.get_close_matches(k, allowed, n=1))]
        return (f"unknown config key(s) {extra} in {where}" + (f" ({'; '.join(hints)})" if hints else "")
                + f"; allowed keys: {allowed}")
    if err.validator == "required":
        return f"config section '{key}' lacks a required key: {err.message}"
    rule = {
        "exclusiveMinimum": f"must be > {err.validator_value}",
        "minimum": f"must be >= {err.validator_value}",
        "exclusiveMaximum": f"must be < {err.validator_value}",
        "maximum": f"must be <= {err.validator_value}",
        "enum": f"must be one of {err.validator_value}",
        "type": f"must be of type {err.validator_value}",
    }.get(err.validator, err.message)
    return f"config key '{key}' = {err.instance!r} is not allowed: {rule}" + (f" ({desc})" if desc else "")


def validate(config, schema):
    """Validate ``config`` in place (defaults filled); raise ConfigError naming the key."""
    validator = _Validator(schema)
    errors = sorted(validator.iter_errors(config), key=lambda e: list(e.absolute_path))
    if errors:
        raise ConfigError("; ".join(_describe(e) for e in errors))
    return config


def load_case(path_or_dict):
    """Read a case from a YAML file (or take a dict), validate it and check its consistency."""
    if isinstance(path_or_dict, dict):
        case = _copy(path_or_dict)
    else:
        case = load_yaml(path_or_dict)
    validate(case, load_schema("case"))
    _check_case(case)
    return case


MATERIAL_KEYS = {
    "elastic": {"required": ["density", "youngs_modulus", "poisson_ratio"], "defaults": {}},
    "steel": {"required": ["density", "youngs_modulus", "poisson_ratio", "yield_strength",
                           "hardening_modulus", "fracture_strain"],
              "defaults": {"rate_effects": {"yield": True}}, "optional": ["hardening_curve"]},
    "concrete": {"required": ["compressive_strength"],
                 "defaults": {"density": 2400.0, "poisson_ratio": 0.2, "fracture_energy": 120.0,
                              "dp_calibration": "biaxial", "biaxial_strength_ratio": 1.16,
                              "confinement_factor": 4.1, "cap_hardening": "printed",
                              "cap_height_factor": 2.5, "cap_strain_scale": 1.0, "compaction_modulus": 7.92e9,
                              "shear_retention": 0.0, "crack_friction": 0.0, "crack_frame": "fixed",
                              "rate_effects": {"compression": True, "tension": True}},
                 "optional": ["youngs_modulus", "tensile_strength"]},
}


def elastic_moduli(E, nu):
    """(G, K, lambda) of isotropic elasticity: E / (2 (1 + nu)), E / (3 (1 - 2 nu)),
    E nu / ((1 + nu) (1 - 2 nu))."""
    return E / (2 * (1 + nu)), E / (3 * (1 - 2 * nu)), E * nu / ((1 + nu) * (1 - 2 * nu))


def check_material(mat, where="material", spacing=None):
    """Model-specific required keys, defaults and consistency of one material (in place)."""
    from .materials import concrete_defaults

    # schema check of the material alone, nested under its path so errors name the full key
    schema = load_schema("case")["properties"]["material"]
    doc, doc_schema = {}, {}
    parts = where.split(".")
    node, snode = doc, doc_schema
    for part in parts[:-1]:
        node[part] = {}
        snode.update(type="object", properties={part: {}})
        node, snode = node[part], snode["properties"][part]
    node[parts[-1]] = mat
    snode.update(type="object", properties={parts[-1]: schema})
    validate(doc, doc_schema)
    spec = MATERIAL_KEYS[mat["model"]]
    allowed = {"model", *spec["required"], *spec["defaults"], *spec.get("optional", [])}
    extra = sorted(set(mat) - allowed)
    if extra:
        raise ConfigError(f"config key(s) {extra} in '{where}' are not used by model "
                          f"'{mat['model']}'; allowed keys: {sorted(allowed)}")
    missing = [k for k in spec["required"] if k not in mat]
    if missing:
        raise ConfigError(f"config section '{where}' (model '{mat['model']}') lacks required "
                          f"key(s) {missing}")
    for key, value in spec["defaults"].items():
        if isinstance(value, dict):
            mat[key] = {**value, **mat.get(key, {})}
            unused = sorted(set(mat[key]) - set(value))
            if unused:
                raise ConfigError(f"config key(s) {unused} in '{where}.{key}' are not used by "
                                  f"model '{mat['model']}'; allowed: {sorted(value)}")
        else:
            mat.setdefault(key, value)
    if mat.get("hardening_curve") is not None:
        _check_curve(mat["hardening_curve"], f"{where}.hardening_curve")
    if mat["model"] == "concrete":
        concrete_defaults(mat)
        fc, ft = mat["compressive_strength"], mat["tensile_strength"]
        if ft >= fc:
            raise ConfigError(f"config key '{where}.tensile_strength' = {ft} is not allowed: must "
                              f"be below {where}.compressive_strength = {fc}")
        if mat["crack_frame"] == "rotating":
            for key in ("crack_friction", "shear_retention"):
                if mat[key] > 0:
                    raise ConfigError(f"config key '{where}.{key}' = {mat[key]} is not allowed with "
                                      f"{where}.crack_frame = rotating: a rotating crack lies in the principal "
                                      "directions and carries no shear; use 0 or crack_frame: fixed")
        K = elastic_moduli(mat["youngs_modulus"], mat["poisson_ratio"])[1]
        if mat["cap_hardening"] == "compaction" and mat["compaction_modulus"] >= K:
            raise ConfigError(f"config key '{where}.compaction_modulus' = {mat['compaction_modulus']:.4g} is not "
                              f"allowed: the crush curve's slope must be below the bulk modulus E / (3 (1 - 2 nu)) "
                              f"= {K:.4g} Pa")
        if spacing is not None:
            limit = 2 * mat["fracture_energy"] * mat["youngs_modulus"] / ft ** 2
            if spacing >= limit:
                raise ConfigError(
                    f"config key 'geometry.spacing' = {spacing} is not allowed with "
                    f"{where}.fracture_energy = {mat['fracture_energy']}: the crack band (one "
                    f"spacing) must be below 2 G_f E / f_t^2 = {limit:.4g} m (else snap-back)")
    return mat


def _check_curve(curve, where):
    """A flow-stress curve: as many stresses as strains, from plastic strain 0, strains
    increasing, stresses not falling."""
    ep, sy = curve["plastic_strain"], curve["stress"]
    if len(ep) != len(sy):
        raise ConfigError(f"config key '{where}' has {len(ep)} plastic strains and {len(sy)} stresses: "
                          "give one stress per plastic strain")
    if ep[0] != 0:
        raise ConfigError(f"config key '{where}.plastic_strain' = {ep} is not allowed: it must start at 0")
    if any(b <= a for a, b in zip(ep, ep[1:])):
        raise ConfigError(f"config key '{where}.plastic_strain' = {ep} is not allowed: it must increase")
    if any(b < a for a, b in zip(sy, sy[1:])):
        raise ConfigError(f"config key '{where}.stress' = {sy} is not allowed: it must not fall (no softening)")


def _check_case(case):
    geo = case["geometry"]
    lower, upper, dx = np.array(geo["lower"]), np.array(geo["upper"]), geo["spacing"]
    size = upper - lower
    for k, axis in enumerate("xyz"):
        if size[k] <= 0:
            raise ConfigError(f"config key 'geometry.upper' = {geo['upper']} is not allowed: "
                              f"must exceed geometry.lower = {geo['lower']} along {axis}")
        cells = size[k] / dx
        if abs(cells - round(cells)) > 1e-6 * max(cells, 1.0):
            raise ConfigError(f"config key 'geometry.spacing' = {dx} is not allowed: the box edge "
                              f"along {axis} ({size[k]} m) must be a whole number of spacings")
    check_material(case["material"], spacing=dx)
    for axis, plane in case["symmetry"].items():
        k = "xyz".index(axis)
        if plane is not None and not (np.isclose(plane, lower[k]) or np.isclose(plane, upper[k])):
            raise ConfigError(f"config key 'symmetry.{axis}' = {plane} is not allowed: a symmetry "
                              f"plane must lie on a box face ({lower[k]} or {upper[k]})")
    for n, wall in enumerate(case["walls"]):
        if np.linalg.norm(wall["normal"]) == 0:
            raise ConfigError(f"config key 'walls.{n}.normal' = {wall['normal']} is not allowed: "
                              "must be a non-zero vector")
    if case["time"]["output_interval"] > case["time"]["end"]:
        raise ConfigError(f"config key 'time.output_interval' = {case['time']['output_interval']} "
                          f"is not allowed: must not exceed time.end = {case['time']['end']}")
