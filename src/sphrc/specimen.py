"""RC beam specimens: validated specimen data and the particle generator.

Concrete fills the modelled part of the beam on a cell-centred lattice fitted to the box
(spacings within the nominal dx per axis). Reinforcement is thinner than any practical
particle spacing, so each bar and each stirrup leg is a line of nodes on its design axis,
spaced ~dx along it, each with volume A ds (A the nominal bar area). The nodes become 1-D truss
members bonded to the concrete (reinforcement.py), so a bar's cross-sectional area, axial
stiffness E A and yield force f_y A are exact at every spacing, and its axis sits exactly at
the design position. The steel volume is taken out of the surrounding concrete
(kernel-weighted), so the total mass is right.

Model extents (x along the beam from mid-span, y across from the mid-plane, z up):
quarter x >= 0, y >= 0 (symmetry planes x = 0, y = 0); half x >= 0 (plane x = 0); full.
"""

from dataclasses import dataclass, field

import numpy as np
import yaml

from .config import ConfigError, check_material, load_schema, load_yaml, validate
from .neighbours import build_neighbours
from .particles import lattice_cells, line_points
from .rebar import bar_section

MODELS = tuple(load_schema("impact")["properties"]["model"]["enum"])  # the model extents
CONCRETE_KIND, BAR_KIND, STIRRUP_KIND = 0, 1, 2


def load_specimen(path_or_dict):
    """Read and validate a specimen file (schemas/specimen.schema.yaml)."""
    spec = load_yaml(path_or_dict) if not isinstance(path_or_dict, dict) else dict(path_or_dict)
    validate(spec, load_schema("specimen"))
    if spec["span"] >= spec["length"]:
        raise ConfigError(f"config key 'span' = {spec['span']} is not allowed: must be below "
                          f"length = {spec['length']}")
    entries = [(f"longitudinal_bars.{n}", layer) for n, layer in enumerate(spec["longitudinal_bars"])]
    if "stirrups" in spec:
        entries.append(("stirrups", spec["stirrups"]))
        spec["stirrups"].setdefault("first", spec["stirrups"]["spacing"] / 2)
    for key, entry in entries:
        bar_section(entry, key)
        if "material" not in entry:
            if "size" not in entry:
                raise ConfigError(f"config section '{key}' lacks 'material': a bar given by its diameter "
                                  "names its steel")
            entry["material"] = entry["size"]
    for n, layer in enumerate(spec["longitudinal_bars"]):
        layer.setdefault("side_axis", layer["axis_depth"])
        if layer["count"] > 1 and 2 * layer["side_axis"] >= spec["width"]:
            raise ConfigError(f"config key 'longitudinal_bars.{n}.side_axis' = {layer['side_axis']} "
                              f"is not allowed: must be below width / 2 = {spec['width'] / 2}")
    st = spec["striker"]
    if st.get("diameter", 0.0) > 2 * st["tip_radius"]:
        raise ConfigError(f"config key 'striker.diameter' = {st['diameter']} is not allowed: a spherical "
                          f"cap of radius {st['tip_radius']} is at most {2 * st['tip_radius']} wide")
    _check_geometry(spec)
    return spec


def bar_axes(spec, n):
    """(y positions, z) of the bar axes of ``longitudinal_bars[n]`` across the full section
    (y = 0 at mid-width, z = 0 at the bottom face)."""
    layer, b = spec["longitudinal_bars"][n], spec["width"]
    z = spec["depth"] - layer["axis_depth"] if layer["face"] == "top" else layer["axis_depth"]
    if layer["count"] == 1:
        return np.zeros(1), z
    return np.linspace(-b / 2 + layer["side_axis"], b / 2 - layer["side_axis"], layer["count"]), z


def _check_geometry(spec):
    """Every bar and stirrup inside the section, no two bars overlapping, every bar inside the
    stirrups' hoop and clear of it, the supports on the beam, a striker no wider than the beam:
    a ConfigError naming the key otherwise."""
    L, b, d = spec["length"], spec["width"], spec["depth"]
    axes = []  # (key, y, z, diameter) of every bar
    for n, layer in enumerate(spec["longitudinal_bars"]):
        key = f"longitudinal_bars.{n}"
        dia = bar_section(layer, key)[1]
        if not dia / 2 <= layer["axis_depth"] <= d - dia / 2:
            raise ConfigError(f"config key '{key}.axis_depth' = {layer['axis_depth']} is not allowed: a "
                              f"{dia * 1e3:g} mm bar lies inside the section for {dia / 2:g} to {d - dia / 2:g}")
        if layer["count"] > 1 and layer["side_axis"] < dia / 2:
            raise ConfigError(f"config key '{key}.side_axis' = {layer['side_axis']} is not allowed: a "
                              f"{dia * 1e3:g} mm bar lies inside the section for side_axis >= {dia / 2:g}")
        ys, z = bar_axes(spec, n)
        axes += [(key, y, z, dia) for y in ys]
    for i, (key, y, z, dia) in enumerate(axes):
        for other, y2, z2, dia2 in axes[i + 1:]:
            gap = np.hypot(y2 - y, z2 - z)
            if gap < (dia + dia2) / 2:
                where = f"bars of '{key}'" if other == key else f"a bar of '{key}' and one of '{other}'"
                raise ConfigError(f"config section '{key}' is not allowed: {where} overlap (axes "
                                  f"{gap * 1e3:.1f} mm apart, diameters {dia * 1e3:g} and {dia2 * 1e3:g} mm)")
    if "stirrups" in spec:
        st = spec["stirrups"]
        dia = bar_section(st, "stirrups")[1]
        if not dia / 2 <= st["axis_cover"] < min(b, d) / 2:
            raise ConfigError(f"config key 'stirrups.axis_cover' = {st['axis_cover']} is not allowed: a "
                              f"{dia * 1e3:g} mm stirrup lies inside the section for {dia / 2:g} <= axis_cover "
                              f"< {min(b, d) / 2:g}")
        for key, y, z, dia_bar in axes:  # a bar lies inside the hoop, clear of its legs
            clear = (dia + dia_bar) / 2
            room = min(z - st["axis_cover"], d - st["axis_cover"] - z, b / 2 - st["axis_cover"] - abs(y))
            if room < clear - 1e-9:
                raise ConfigError(f"config key 'stirrups.axis_cover' = {st['axis_cover']} is not allowed with "
                                  f"'{key}': a bar at y = {y:g}, z = {z:g} lies {room * 1e3:.1f} mm from a "
                                  f"stirrup leg, less than the {clear * 1e3:.1f} mm that keeps the {dia_bar * 1e3:g} "
                                  f"mm bar and the {dia * 1e3:g} mm stirrup apart inside the hoop")
        if st["first"] > L / 2 - spec["end_cover"]:
            raise ConfigError(f"config key 'stirrups.first' = {st['first']} is not allowed: the first stirrup "
                              f"must lie within the bars, at most {L / 2 - spec['end_cover']:g} from mid-span")
    sup = spec["supports"]
    if spec["span"] / 2 + sup["radius"] > L / 2:
        raise ConfigError(f"config key 'supports.radius' = {sup['radius']} is not allowed: a support at "
                          f"span / 2 = {spec['span'] / 2:g} with that radius reaches beyond the beam's end "
                          f"at {L / 2:g}")
    if spec["striker"].get("diameter", 0.0) > b:
        raise ConfigError(f"config key 'striker.diameter' = {spec['striker']['diameter']} is not allowed: "
                          f"the striker would bear beyond the beam's width {b}")


@dataclass
class SpecimenModel:
    """Particles of a specimen model and what they represent."""

    spec: dict
    model: str
    spacing: float
    X: np.ndarray  # (N, 3) m
    vol: np.ndarray  # (N,) m^3
    material: np.ndarray  # (N,) int32 index into ``materials``
    kind: np.ndarray  # (N,) 0 concrete, 1 longitudinal bar, 2 stirrup
    bar: np.ndarray  # (N,) index into ``bars`` (-1: concrete)
    materials: list  # validated material dicts
    material_names: list
    bars: list = field(default_factory=list)  # dicts: name, size, area, y, z, length, material
    planes: np.ndarray = field(default_factory=lambda: np.full(3, np.nan))
    h_ratio: float = 1.2  # smoothing length / spacing used to displace the concrete volume

    @property
    def rho0(self):
        return np.array([m["density"] for m in self.materials])[self.material]

    @property
    def mass(self):
        return self.rho0 * self.vol

    def nominal_mass(self):
        """Geometry x density of the modelled part: concrete box less steel, plus steel."""
        lo, hi = model_box(self.spec, self.model)
        steel = sum(b["area"] * b["length"] * self.materials[b["material"]]["density"] for b in self.bars)
        v_steel = sum(b["area"] * b["length"] for b in self.bars)
        rho_c = self.materials[0]["density"]
        return (np.prod(hi - lo) - v_steel) * rho_c + steel

    def reinforcement_lines(self):
        """The bars and stirrup legs as lines for reinforcement.build_members."""
        return [{"nodes": np.arange(b["first"], b["first"] + b["count"]), "area": b["area"],
                 "diameter": b["diameter"], "material": b["material"], "segment_length": b["segment_length"],
                 "direction": b["direction"],
                 "mirror_start": b["mirror_start"], "mirror_end": b["mirror_end"], "closed_to": b["closed_to"]}
                for b in self.bars]

    def summary(self):
        """Lines: particle counts per material, steel area per bar, mass against nominal."""
        lines = [f"{self.spec['name']} {self.model} model at dx = {self.spacing * 1e3:g} mm: "
                 f"{len(self.X)} particles"]
        for k, name in enumerate(self.material_names):
            lines.append(f"  {name:10s} {int((self.material == k).sum()):8d} particles")
        for b_id, b in enumerate(self.bars):
            if b["kind"] != BAR_KIND:
                continue
            sel = self.bar == b_id
            area = self.vol[sel].sum() / b["length"]
            lines.append(f"  bar {b['name']:18s} {b['size']}: area {area * 1e6:7.2f} mm^2 "
                         f"(nominal {b['area'] * 1e6:.2f}), axis y = {b['y'] * 1e3:.1f} mm, z = {b['z'] * 1e3:.1f} mm")
        m, m0 = self.mass.sum(), self.nominal_mass()
        lines.append(f"  mass {m:.3f} kg (nominal {m0:.3f} kg, {100 * (m / m0 - 1):+.3f} %)")
        return lines


def symmetry_planes(model):
    """Symmetry-plane coordinates on x, y, z (NaN: none) of a model extent."""
    return np.array([0.0 if model != "full" else np.nan, 0.0 if model == "quarter" else np.nan, np.nan])


def model_box(spec, model):
    """Lower and upper corner of the modelled part of the beam."""
    L, b, d = spec["length"], spec["width"], spec["depth"]
    if model not in MODELS:
        raise ConfigError(f"config key 'model' = {model!r} is not allowed: must be one of {list(MODELS)}")
    lo = np.array([0.0 if model != "full" else -L / 2, 0.0 if model == "quarter" else -b / 2, 0.0])
    return lo, np.array([L / 2, b / 2, d])


def fitted_lattice(lower, upper, dx):
    """Cell-centred lattice filling [lower, upper] with per-axis spacings closest to dx."""
    counts, steps = lattice_cells(lower, upper, dx)
    axes = [lower[k] + (np.arange(counts[k]) + 0.5) * steps[k] for k in range(3)]
    grid = np.meshgrid(*axes, indexing="ij")
    return np.stack([g.ravel() for g in grid], axis=1), float(np.prod(steps))


def build_specimen(spec, materials, spacing, model="quarter", h_ratio=1.2):
    """Particles of ``spec`` at ``spacing`` for the ``model`` extent; ``materials`` maps names to
    material dicts (resources/materials.yaml)."""
    spec = load_specimen(spec)
    _check_spacing(spec, spacing)
    lo, hi = model_box(spec, model)
    names, mats = _specimen_materials(spec, materials, spacing)

    Xc, vc = fitted_lattice(lo, hi, spacing)
    parts_X, parts_v, parts_m, parts_k, parts_b = [Xc], [np.full(len(Xc), vc)], [np.zeros(len(Xc), int)], \
        [np.zeros(len(Xc), int)], [np.full(len(Xc), -1)]
    bars = []

    def add(points, ds, entry, kind, info, key, direction, mirror_start=0, mirror_end=0, closed_to=None):
        outside = ~np.all((points >= lo - 1e-12) & (points <= hi + 1e-12), axis=1)
        if outside.any():
            raise ConfigError(f"specimen key '{key}': reinforcement line {info['name']} leaves the "
                              f"modelled part of the beam at {points[outside][0].tolist()} m")
        size, diameter, area = bar_section(entry, key)
        mat_name, count = entry["material"], len(points)
        bars.append({**info, "size": size, "area": float(area), "diameter": float(diameter), "kind": kind,
                     "material": names.index(mat_name), "length": float(ds * count), "z": float(info["z"]),
                     "segment_length": float(ds), "count": count, "first": int(sum(len(x) for x in parts_X)),
                     "direction": [float(c) for c in direction / np.linalg.norm(direction)],
                     "mirror_start": mirror_start, "mirror_end": mirror_end, "closed_to": closed_to})
        parts_X.append(points)
        parts_v.append(np.full(count, area * ds))
        parts_m.append(np.full(count, names.index(mat_name)))
        parts_k.append(np.full(count, kind))
        parts_b.append(np.full(count, len(bars) - 1))

    L, b, d = spec["length"], spec["width"], spec["depth"]
    x_end = L / 2 - spec["end_cover"]
    x0 = 0.0 if model != "full" else -x_end
    for n, layer in enumerate(spec["longitudinal_bars"]):
        ys, z = bar_axes(spec, n)
        for k, y in enumerate(ys):
            if model == "quarter" and abs(y) < 1e-9:
                raise ConfigError(f"longitudinal_bars.{n}: a bar on the mid-plane y = 0 cannot be cut "
                                  "by the quarter model's symmetry plane; use model: half")
            if model == "quarter" and y < 0:
                continue
            pts, ds = line_points(np.array([x0, y, z]), np.array([x_end, y, z]), spacing)
            add(pts, ds, layer, BAR_KIND, {"name": f"{layer['face']}-{k}", "y": float(y), "z": z},
                f"longitudinal_bars.{n}", np.array([1.0, 0.0, 0.0]), mirror_start=1 if model != "full" else 0)
    st = spec.get("stirrups")  # optional
    ac = st["axis_cover"] if st else 0.0
    ys, zs = b / 2 - ac, (ac, d - ac)
    xs = np.arange(st["first"], x_end + 1e-12, st["spacing"]) if st else np.zeros(0)
    xs = np.concatenate([-xs[::-1], xs]) if model == "full" else xs
    for k, x in enumerate(xs):
        legs = [((-ys, zs[0]), (ys, zs[0])), ((ys, zs[0]), (ys, zs[1])),
                ((ys, zs[1]), (-ys, zs[1])), ((-ys, zs[1]), (-ys, zs[0]))]
        if model == "quarter":
            legs = [((0.0, zs[0]), (ys, zs[0])), ((ys, zs[0]), (ys, zs[1])), ((ys, zs[1]), (0.0, zs[1]))]
        # the legs of one stirrup are chained (closed in the half and full models); in the
        # quarter model the first and last legs end at the symmetry plane y = 0
        first = len(bars)
        for leg, (p, q) in enumerate(legs):
            pts, ds = line_points(np.array([x, *p]), np.array([x, *q]), spacing)
            last = leg == len(legs) - 1
            add(pts, ds, st, STIRRUP_KIND, {"name": f"stirrup-{k}-{leg}", "y": float(p[0]), "z": float(p[1])},
                "stirrups", np.array([0.0, q[0] - p[0], q[1] - p[1]]),
                mirror_start=2 if model == "quarter" and leg == 0 else 0,
                mirror_end=2 if model == "quarter" and last else 0,
                closed_to=None if model == "quarter" and last else (first if last else len(bars) + 1))

    X = np.concatenate(parts_X)
    vol = np.concatenate(parts_v)
    kind = np.concatenate(parts_k)
    _displace_concrete(X, vol, kind, h_ratio * spacing)
    return SpecimenModel(spec, model, spacing, X, vol, np.concatenate(parts_m).astype(np.int32), kind,
                         np.concatenate(parts_b), mats, names, bars, symmetry_planes(model), h_ratio)


def _check_spacing(spec, spacing):
    """Refuse a spacing that puts a bar's axis outside the concrete particles: the outermost lie
    spacing / 2 inside each face, and a bar is coupled to the concrete around it."""
    covers = [(f"longitudinal_bars.{n}", min(layer["axis_depth"], layer["side_axis"] if layer["count"] > 1 else np.inf))
              for n, layer in enumerate(spec["longitudinal_bars"])]
    if "stirrups" in spec:
        covers.append(("stirrups", spec["stirrups"]["axis_cover"]))
    for key, cover in covers:
        if cover < spacing / 2:
            raise ConfigError(f"config key 'spacing' = {spacing} is not allowed for this specimen: the axis of "
                              f"'{key}' lies {cover:g} m from a face, outside the concrete particles "
                              f"(spacing / 2 inside it); use spacing <= {2 * cover:g}")


def _specimen_materials(spec, materials, spacing):
    """Names and validated dicts of the specimen's materials: concrete first, then the steels."""
    names = [spec["concrete"]]
    steels = [layer["material"] for layer in spec["longitudinal_bars"]]
    steels += [spec["stirrups"]["material"]] if "stirrups" in spec else []
    for name in steels:
        if name not in names:
            names.append(name)
    mats = []
    for name in names:
        if name not in materials:
            raise ConfigError(f"material {name!r} named by specimen {spec['name']} is not in the "
                              f"materials file; it has {sorted(materials)}")
        mats.append(check_material(dict(materials[name]), where=f"materials.{name}", spacing=spacing))
    if mats[0]["model"] not in ("concrete", "elastic"):
        raise ConfigError(f"specimen key 'concrete' = {names[0]!r} is not allowed: its model is "
                          f"{mats[0]['model']!r}; must be 'concrete' (or 'elastic' for verification runs)")
    return names, mats


def _displace_concrete(X, vol, kind, h):
    """Take each steel particle's volume out of the concrete particles within its kernel
    support, in equal shares (a bar can be wider than a particle spacing, so the share must
    not pile up on the nearest particles)."""
    nl = build_neighbours(X, h)
    steel = np.nonzero(kind != CONCRETE_KIND)[0]
    take = np.zeros(len(X))
    for i in steel:
        sl = slice(nl.offsets[i], nl.offsets[i + 1])
        j = nl.j[sl]
        w = (kind[j] == CONCRETE_KIND).astype(float)
        take[j] += vol[i] * w / w.sum()
    concrete = kind == CONCRETE_KIND
    left = 1 - take[concrete] / vol[concrete]
    if left.min() < 0.2:
        raise ConfigError(f"the reinforcement displaces {100 * (1 - left.min()):.0f} % of a concrete "
                          "particle: the spacing is too coarse for these bars")
    vol[concrete] -= take[concrete]


def specimen_dataset(model):
    """The particles of a specimen model as an xarray Dataset (CF attributes)."""
    import xarray as xr

    def v(dims, arr, units, long_name):
        return (dims, np.asarray(arr), {"units": units, "long_name": long_name})

    return xr.Dataset({
        "position": v(("particle", "component"), model.X, "m", "reference position"),
        "volume": v("particle", model.vol, "m3", "particle volume"),
        "mass": v("particle", model.mass, "kg", "particle mass"),
        "material_index": v("particle", model.material, "1", "index into the material_names attribute"),
        "kind": v("particle", model.kind, "1", "0 concrete, 1 longitudinal bar, 2 stirrup"),
        "bar_index": v("particle", model.bar, "1", "reinforcement line of the particle (-1: concrete)"),
    }, coords={"component": ("component", ["x", "y", "z"], {"long_name": "vector component"})},
        attrs={"material_names": ",".join(model.material_names), "model": model.model,
               "spacing_m": model.spacing, "smoothing_length_ratio": model.h_ratio, "summary": "\n".join(model.summary()),
               "specimen_config": yaml.safe_dump(model.spec, sort_keys=True),
               "bars": yaml.safe_dump(model.bars, sort_keys=True)})


def load_specimen_model(path, spec, materials, spacing, model, h_ratio):
    """The particles written by ``sphrc specimen`` (``specimen_dataset``), checked against the
    specimen, spacing and model extent they must belong to; materials as in build_specimen."""
    import xarray as xr

    spec = load_specimen(spec)
    with xr.open_dataset(path) as ds:
        stored = yaml.safe_load(ds.attrs["specimen_config"])
        have = {"spacing": float(ds.attrs["spacing_m"]), "model": ds.attrs["model"],
                "solver.smoothing_length_ratio": float(ds.attrs["smoothing_length_ratio"])}
        want = {"spacing": spacing, "model": model, "solver.smoothing_length_ratio": h_ratio}
        wrong = [(k, have[k], want[k]) for k in have
                 if (have[k] != want[k] if isinstance(want[k], str) else not np.isclose(have[k], want[k]))]
        if stored != yaml.safe_load(yaml.safe_dump(spec, sort_keys=True)):
            wrong.append(("specimen", "the particles' specimen", "this specimen file"))
        if wrong:
            raise ConfigError(f"config key 'particles' = {str(path)!r} is not allowed: it was generated "
                              "with " + ", ".join(f"{k} = {a!r} (this case: {b!r})" for k, a, b in wrong))
        names, mats = _specimen_materials(spec, materials, spacing)
        if ds.attrs["material_names"].split(",") != names:
            raise ConfigError(f"config key 'particles' = {str(path)!r}: its materials "
                              f"{ds.attrs['material_names']} differ from the specimen's {names}")
        return SpecimenModel(spec, model, float(ds.attrs["spacing_m"]), ds.position.values.copy(),
                             ds.volume.values.copy(), ds.material_index.values.astype(np.int32),
                             ds.kind.values.copy(), ds.bar_index.values.copy(), mats, names,
                             yaml.safe_load(ds.attrs["bars"]), symmetry_planes(model), h_ratio)
