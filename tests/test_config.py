"""Bad input stops before any computation with a message naming key, value and rule."""

import copy
from pathlib import Path

import pytest

from references import STEEL
from sphrc.config import ConfigError, load_case, load_yaml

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


def test_enumerations_and_defaults_live_in_the_schemas():
    """The model extents, bar sizes and solver defaults have one source: the schemas (and
    rebar.JIS_BARS for the bar sizes); code, CLI and the workflow schema read or match them."""
    from sphrc.config import load_schema, schema_default
    from sphrc.impact import FACTOR
    from sphrc.specimen import MODELS

    workflow = load_yaml(Path(__file__).parents[1] / "workflow/schemas/config.schema.yaml")
    assert list(MODELS) == load_schema("impact")["properties"]["model"]["enum"]
    assert workflow["properties"]["study"]["properties"]["model"]["enum"] == list(MODELS) == list(FACTOR)
    assert "enum" not in load_schema("specimen")["properties"]["longitudinal_bars"]["items"]["properties"]["size"]
    assert schema_default("case", "solver.cfl") == 0.3 and schema_default("case", "solver.smoothing_length_ratio") == 1.2


def test_the_impact_solver_defaults_come_from_the_impact_schema():
    from sphrc.config import load_schema
    from sphrc.impact import load_impact_case

    root = Path(__file__).parents[1]
    case = load_impact_case(root / "examples/impacts/S1616_H1.2_dx25.yaml")
    x = load_schema("impact")["properties"]["solver"]["x-defaults"]
    assert case["solver"]["contact_stiffness"] == x["contact_stiffness"] == 10.0
    assert load_schema("case")["properties"]["solver"]["properties"]["contact_stiffness"]["default"] == 1.0
    assert case["solver"]["contact_surface"] == x["contact_surface"] == "faces"
    assert load_schema("case")["properties"]["solver"]["properties"]["contact_surface"]["default"] == "particles"


def test_measurement_defaults_of_the_library_and_the_workflow_schema_agree():
    from sphrc.study import MEASUREMENT

    workflow = load_yaml(Path(__file__).parents[1] / "workflow/schemas/config.schema.yaml")
    props = workflow["properties"]["study"]["properties"]["measurement"]["properties"]
    assert {k: v["default"] for k, v in props.items()} == MEASUREMENT


def test_relative_paths_in_a_case_file_are_read_from_its_directory(tmp_path, monkeypatch):
    from sphrc.impact import load_impact_case

    root = Path(__file__).resolve().parents[1]
    example = root / "examples" / "impacts" / "S1616_H1.2_dx25.yaml"
    monkeypatch.chdir(tmp_path)  # not the repository: the paths still resolve
    case = load_impact_case(example)
    assert Path(case["specimen"]) == root / "resources" / "specimens" / "S1616.yaml"
    assert Path(case["materials"]) == root / "resources" / "materials.yaml"
    # the same file copied elsewhere, without its files: the error says where they were looked for
    (tmp_path / "copied.yaml").write_text(example.read_text())
    with pytest.raises(ConfigError, match=r"'specimen' = '.*resources/specimens/S1616.yaml' is not allowed: no "
                                          r"such file \(a relative path in a case file is read from the case file"):
        load_impact_case(tmp_path / "copied.yaml")
