"""Specimen generator: reinforcement representation, positions and mass."""

from pathlib import Path

import numpy as np
import pytest

from sphrc.config import ConfigError, load_yaml
from sphrc.rebar import JIS_BARS
from sphrc.specimen import BAR_KIND, build_specimen, load_specimen

ROOT = Path(__file__).resolve().parents[1]
MATERIALS = load_yaml(ROOT / "resources" / "materials.yaml")["materials"]


@pytest.mark.parametrize("name", ["S1616", "S1322"])
@pytest.mark.parametrize("dx", [0.010, 0.015, 0.025])
def test_bar_area_position_and_mass(name, dx):
    # acceptance: steel area per bar within 2 % of nominal, bar axes at the design position
    # within dx/4, total mass within 1 % of geometry x density, at dx = 10, 15, 25 mm
    spec = load_specimen(ROOT / "resources" / "specimens" / f"{name}.yaml")
    m = build_specimen(spec, MATERIALS, dx, "quarter")
    layers = {layer["face"]: layer for layer in spec["longitudinal_bars"]}
    assert [b for b in m.bars if b["kind"] == BAR_KIND], "no bars generated"
    bar_length = spec["length"] / 2 - spec["end_cover"]  # quarter model: mid-span to bar end
    st = spec["stirrups"]
    half_hoop = 2 * (spec["width"] / 2 - st["axis_cover"]) + spec["depth"] - 2 * st["axis_cover"]
    hoops = {}
    for b_id, b in enumerate(m.bars):
        sel = m.bar == b_id
        if b["kind"] == BAR_KIND:
            layer = layers[b["name"].split("-")[0]]
            assert abs(m.vol[sel].sum() / bar_length / JIS_BARS[layer["size"]][1] - 1) < 0.02
            z = spec["depth"] - layer["axis_depth"] if layer["face"] == "top" else layer["axis_depth"]
            y = spec["width"] / 2 - layer["side_axis"]
            assert np.abs(m.X[sel, 2] - z).max() < dx / 4 and np.abs(m.X[sel, 1] - y).max() < dx / 4
            # yield force and axial stiffness follow from the area with the bar's own steel
            assert m.materials[b["material"]]["yield_strength"] == MATERIALS[layer["size"]]["yield_strength"]
        else:
            hoop = b["name"].split("-")[1]
            hoops[hoop] = hoops.get(hoop, 0.0) + m.vol[sel].sum()
    assert hoops
    for v in hoops.values():  # each hoop's steel: A x (half) perimeter
        assert abs(v / (JIS_BARS[st["size"]][1] * half_hoop) - 1) < 0.02
    assert abs(m.mass.sum() / m.nominal_mass() - 1) < 0.01
    assert (m.vol > 0).all()


def test_quarter_half_full_masses_scale():
    spec = load_specimen(ROOT / "resources" / "specimens" / "S1616.yaml")
    masses = {model: build_specimen(spec, MATERIALS, 0.025, model).mass.sum() for model in ("quarter", "half", "full")}
    assert abs(masses["half"] / masses["quarter"] - 2) < 1e-3
    assert abs(masses["full"] / masses["quarter"] - 4) < 1e-3
    # the whole beam by hand: 1.7 x 0.25 x 0.15 m of concrete at 2400 kg/m^3 (153.0 kg), plus
    # the steel's excess density 7850 - 2400 in 4 D16 bars of 1.65 m (198.6 mm^2) and 22 D10 hoops
    # (71.33 mm^2, stirrups every 75 mm from 37.5 mm, axis perimeter 2 (0.096 + 0.196) m): 165.1 kg.
    # The generator takes the steel volume out of the concrete exactly, so the two agree to
    # round-off (measured 2e-16); tolerance 1e-9.
    hand = 1.7 * 0.25 * 0.15 * 2400 + (7850 - 2400) * (4 * 198.6e-6 * 1.65 + 22 * 71.33e-6 * 2 * (0.096 + 0.196))
    assert masses["full"] == pytest.approx(hand, rel=1e-9)


def test_missing_material_and_bad_geometry_are_rejected():
    spec = load_specimen(ROOT / "resources" / "specimens" / "S1616.yaml")
    with pytest.raises(ConfigError, match="'D16'"):
        build_specimen(spec, {"concrete": MATERIALS["concrete"]}, 0.025)
    bad = dict(spec, span=2.0)
    with pytest.raises(ConfigError, match="'span' = 2.0"):
        load_specimen(bad)


def test_generated_particles_round_trip_and_refuse_another_spacing(tmp_path):
    # the workflow's chain: particles written by `sphrc specimen` are what the run uses; read
    # back they equal the generator's arrays exactly, and a case with another spacing or
    # model extent is refused, naming the key
    from sphrc.specimen import load_specimen_model, specimen_dataset

    path = ROOT / "resources" / "specimens" / "S1322.yaml"
    m = build_specimen(path, MATERIALS, 0.025, "quarter", 1.2)
    specimen_dataset(m).to_netcdf(tmp_path / "p.nc")
    back = load_specimen_model(tmp_path / "p.nc", path, MATERIALS, 0.025, "quarter", 1.2)
    for name in ("X", "vol", "material", "kind", "bar"):
        np.testing.assert_array_equal(getattr(back, name), getattr(m, name), err_msg=name)
    assert back.bars == m.bars and back.material_names == m.material_names
    np.testing.assert_array_equal(back.planes, m.planes)
    with pytest.raises(ConfigError, match=r"'particles'.*spacing = 0.025 \(this case: 0.02\)"):
        load_specimen_model(tmp_path / "p.nc", path, MATERIALS, 0.02, "quarter", 1.2)
    with pytest.raises(ConfigError, match=r"model = 'quarter' \(this case: 'half'\)"):
        load_specimen_model(tmp_path / "p.nc", path, MATERIALS, 0.025, "half", 1.2)
    with pytest.raises(ConfigError, match="specimen"):
        load_specimen_model(tmp_path / "p.nc", ROOT / "resources" / "specimens" / "S1616.yaml", MATERIALS,
                            0.025, "quarter", 1.2)


def test_a_bar_outside_the_section_is_refused_with_its_key():
    # regression: a bar whose axis lay outside the section used to be dropped without a word
    spec = load_yaml(ROOT / "resources" / "specimens" / "S1616.yaml")
    spec["longitudinal_bars"][1]["axis_depth"] = 0.3  # a bottom bar 50 mm above the beam
    with pytest.raises(ConfigError, match=r"'longitudinal_bars.1.axis_depth' = 0.3 is not allowed: a 15.9 mm bar"):
        build_specimen(spec, MATERIALS, 0.025)


def _s1616(**edits):
    """S1616 with ``edits``: {"section.key": value} (a list index as a key part)."""
    spec = load_yaml(ROOT / "resources" / "specimens" / "S1616.yaml")
    for path, value in edits.items():
        *parents, last = path.split(".")
        node = spec
        for part in parents:
            node = node[int(part)] if part.isdigit() else node[part]
        node[int(last) if last.isdigit() else last] = value
    return spec


@pytest.mark.parametrize("edits, message", [
    # a bar poking out of the bottom face (D16: radius 7.95 mm)
    ({"longitudinal_bars.1.axis_depth": 0.005}, r"'longitudinal_bars.1.axis_depth' = 0.005 is not allowed"),
    ({"longitudinal_bars.1.side_axis": 0.005}, r"'longitudinal_bars.1.side_axis' = 0.005 is not allowed"),
    # two bars of one layer 10 mm apart (D16: 15.9 mm needed)
    ({"longitudinal_bars.1.count": 2, "longitudinal_bars.1.side_axis": 0.07},
     r"'longitudinal_bars.1' is not allowed: bars of 'longitudinal_bars.1' overlap \(axes 10.0 mm apart"),
    # a bottom layer drawn onto the top one
    ({"longitudinal_bars.1.axis_depth": 0.205}, r"a bar of 'longitudinal_bars.0' and one of 'longitudinal_bars.1' overlap"),
    ({"stirrups.axis_cover": 0.003}, r"'stirrups.axis_cover' = 0.003 is not allowed: a 9.53 mm stirrup"),
    ({"stirrups.axis_cover": 0.08}, r"'stirrups.axis_cover' = 0.08 is not allowed"),
    ({"stirrups.first": 0.9}, r"'stirrups.first' = 0.9 is not allowed"),
    # the hoop through a bar: D16 at 40 mm needs the D10 stirrup's axis at most 40 - (15.9 +
    # 9.53) / 2 = 27.3 mm inside the faces (bottom layer and side)
    ({"stirrups.axis_cover": 0.03}, r"'stirrups.axis_cover' = 0.03 is not allowed with 'longitudinal_bars.0': "
                                    r"a bar at .* lies 10.0 mm from a stirrup leg, less than the 12.7 mm"),
    ({"longitudinal_bars.1.side_axis": 0.035}, r"'stirrups.axis_cover' = 0.027 is not allowed with "
                                               r"'longitudinal_bars.1': .* lies 8.0 mm"),
    # a support of 0.2 m radius at 0.7 m reaches past the end at 0.85 m
    ({"supports.radius": 0.2}, r"'supports.radius' = 0.2 is not allowed: .* beyond the beam's end at 0.85"),
    ({"striker.diameter": 0.16}, r"'striker.diameter' = 0.16 is not allowed: the striker would bear beyond"),
])
def test_every_geometric_impossibility_is_refused_with_its_key(edits, message):
    with pytest.raises(ConfigError, match=message):
        load_specimen(_s1616(**edits))


def test_a_spacing_too_coarse_to_place_a_bar_is_refused():
    # the stirrup axis 27 mm inside the faces: spacings up to 54 mm place it among the particles
    build_specimen(_s1616(), MATERIALS, 0.025)
    with pytest.raises(ConfigError, match=r"'spacing' = 0.07 is not allowed .* 'stirrups' lies 0.027 m from a face"):
        build_specimen(_s1616(), MATERIALS, 0.07)
    with pytest.raises(ConfigError, match=r"'longitudinal_bars.0' lies 0.02 m .* use spacing <= 0.04"):
        build_specimen(_s1616(**{"longitudinal_bars.0.axis_depth": 0.02, "stirrups.axis_cover": 0.005}), MATERIALS, 0.05)


def test_stirrup_legs_are_chained_and_bars_mirrored_at_the_symmetry_plane():
    # the quarter model: a longitudinal bar starts at x = 0 with a mirror element, a stirrup's
    # three legs are chained and its two end legs meet their images at y = 0
    model = build_specimen(load_yaml(ROOT / "resources" / "specimens" / "S1616.yaml"), MATERIALS, 0.025)
    lines = model.reinforcement_lines()
    names = [b["name"] for b in model.bars]
    bar = lines[names.index("bottom-1")]
    k = names.index("stirrup-0-0")
    leg0, leg1, leg2 = lines[k:k + 3]
    assert bar["mirror_start"] == 1 and bar["closed_to"] is None
    assert leg0["mirror_start"] == 2 and leg0["closed_to"] == k + 1
    assert leg1["closed_to"] == k + 2 and leg2["mirror_end"] == 2 and leg2["closed_to"] is None
