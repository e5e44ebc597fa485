"""Bad input stops before any computation with a message naming key, value and rule."""

import copy

import pytest

from references import STEEL
from sphrc.config import ConfigError, load_case

GOOD = {
    "geometry": {"lower": [0, 0, 0], "upper": [0.1, 0.02, 0.02], "spacing": 0.005},
    "material": STEEL,
    "time": {"end": 1e-4},
}


def modified(path, value):
    case = copy.deepcopy(GOOD)
    node = case
    for key in path[:-1]:
        node = node.setdefault(key, {})
    node[path[-1]] = value
    return case


def test_good_case_gets_defaults():
    case = load_case(GOOD)
    assert case["solver"]["cfl"] == 0.3
    assert case["solver"]["gradient_correction"] == "quadratic"
    assert case["solver"]["hourglass_coefficient"] == 1.0
    assert case["solver"]["crack_band_factor"] == 2.0
    assert case["solver"]["hourglass_damage_floor"] == 0.25
    assert case["bond"]["law"] == "fib2010"
    assert case["symmetry"] == {"x": None, "y": None, "z": None}


@pytest.mark.parametrize("path,value,expect", [
    (("material", "colour"), "grey", ["unknown config key", "'colour'", "'material'", "density"]),
    (("solvr",), {}, ["unknown config key", "'solvr'", "solver"]),
    (("material", "youngs_modulus"), -2e11, ["'material.youngs_modulus'", "-2", "must be > 0"]),
    (("material", "poisson_ratio"), 0.5, ["'material.poisson_ratio'", "0.5", "must be < 0.5"]),
    (("material", "poisson_ratio"), 0.7, ["'material.poisson_ratio'", "0.7", "must be < 0.5"]),
    (("solver", "cfl"), "fast", ["'solver.cfl'", "'fast'", "type number"]),
    (("geometry", "spacing"), 0.003, ["'geometry.spacing'", "0.003", "whole number of spacings"]),
    (("symmetry", "x"), 0.05, ["'symmetry.x'", "0.05", "box face"]),
    (("solver", "hourglass_coefficient"), -1.0, ["'solver.hourglass_coefficient'", "-1.0", "must be >= 0"]),
    (("bond", "law"), "glue", ["'bond.law'", "'glue'", "fib2010"]),
])
def test_bad_value_names_key_value_and_rule(path, value, expect):
    with pytest.raises(ConfigError) as err:
        load_case(modified(path, value))
    for text in expect:
        assert text in str(err.value)
