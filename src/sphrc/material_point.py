"""Material-point driver: one point of a material through a prescribed strain / stress path.

It calls the same point-wise update as the SPH loop (materials._update_stress). A path is a
list of segments; in each, the velocity gradient L is prescribed except for the components
listed as ``stress_free``, whose strain rates are found at every step (Newton iteration,
with the elastic stiffness first and a finite-difference tangent once the material flows) so
that those stress components stay zero (e.g. uniaxial stress) or at the value ``held_stress``
gives them (a confining pressure).
"""

import copy

import numpy as np
import xarray as xr

from .config import ConfigError, check_material, elastic_moduli, load_schema, load_yaml, validate
from .materials import WORK_MATRICES, MaterialTable, _update_stress
from .state import (NSTATE, S_DAMAGE, S_DIF_C, S_DIF_T, S_EPSP, S_EQPS, S_EVP, S_FRAME, S_RATE,
                    S_SEFF, S_UNCONVERGED, S_WD, S_WP)

AXES = {"xx": (0, 0), "yy": (1, 1), "zz": (2, 2), "xy": (0, 1), "xz": (0, 2), "yz": (1, 2)}


def _normal_path(rates, strain, rate, steps, free, held=None):
    """Segment of normal strain rates ``rates`` x sign(strain) |rate| (1/s), lasting until the
    loaded measure reaches ``strain``; ``free`` components solved for zero (or ``held``) stress."""
    seg = {"L": np.diag(rates) * np.sign(strain) * abs(rate), "duration": abs(strain / rate), "steps": steps,
           "stress_free": list(free)}
    if held:
        seg["held_stress"] = held
    return seg


def uniaxial(rate, strain, steps, axis="xx"):
    """Segment: uniaxial stress along ``axis`` to total strain ``strain`` at |rate| (1/s)."""
    a = AXES[axis][0]
    return _normal_path(np.eye(3)[a], strain, rate, steps, [k for k in ("xx", "yy", "zz") if k != axis])


def confined(rate, strain, steps, lateral):
    """Segment: compression along xx to total strain ``strain`` at |rate| (1/s) with yy and zz
    held at the stress ``lateral`` (Pa; negative: confining pressure), a triaxial test."""
    return _normal_path([1.0, 0.0, 0.0], strain, rate, steps, ["yy", "zz"], {"yy": lateral, "zz": lateral})


def biaxial(rate, strain, steps):
    """Segment: equal strain rates along xx and yy to ``strain``, zz stress-free (plane stress)."""
    return _normal_path([1.0, 1.0, 0.0], strain, rate, steps, ["zz"])


def hydrostatic(rate, volumetric_strain, steps):
    """Segment: equal normal strain rates, trace(eps) reaching ``volumetric_strain``."""
    return _normal_path(np.full(3, 1.0 / 3.0), volumetric_strain, rate, steps, [])


def segments_from_config(path):
    """Segments of a validated ``path`` list (material_point.schema.yaml)."""
    segs = []
    for n, seg in enumerate(path):
        if seg["kind"] in ("uniaxial", "hydrostatic"):
            if "strain" not in seg:
                raise ConfigError(f"config section 'path.{n}' ({seg['kind']}) lacks required key 'strain'")
            if seg["kind"] == "uniaxial":
                segs.append(uniaxial(seg["rate"], seg["strain"], seg["steps"], seg["axis"]))
            else:
                segs.append(hydrostatic(seg["rate"], seg["strain"], seg["steps"]))
        else:
            missing = [k for k in ("L", "duration") if k not in seg]
            if missing:
                raise ConfigError(f"config section 'path.{n}' (general) lacks required key(s) {missing}")
            held = set(seg["held_stress"]) - set(seg["stress_free"])
            if held:
                raise ConfigError(f"config key 'path.{n}.held_stress' names {sorted(held)}, not allowed: "
                                  "only components listed in stress_free can be held")
            segs.append({"L": np.array(seg["L"], float), "duration": seg["duration"],
                         "steps": seg["steps"], "stress_free": seg["stress_free"], "held_stress": seg["held_stress"]})
    return segs


def run_config(path_or_dict):
    """Validate a material-point file and drive it; returns (Dataset, validated config)."""
    cfg = load_yaml(path_or_dict) if not isinstance(path_or_dict, dict) else copy.deepcopy(path_or_dict)
    validate(cfg, load_schema("material_point"))
    segs = segments_from_config(cfg["path"])
    ds = drive(cfg["material"], segs, spacing=cfg["spacing"])
    return ds, cfg


def drive(material, segments, spacing=0.01, state=None, stress=None):
    """Drive a validated (or raw) material dict through ``segments``; returns a Dataset of the
    stress, strain, plastic strain, damage and DIF histories. ``spacing`` is the crack band."""
    mat = check_material(_validated_material(material), spacing=spacing)
    table = MaterialTable.build([mat], np.zeros(1, dtype=np.int64), spacing)
    model, prm = int(table.model[0]), table.params[0]
    st = np.zeros(NSTATE) if state is None else state.copy()
    if state is None:
        st[S_FRAME:S_FRAME + 9] = np.eye(3).ravel()
    sig = np.zeros((3, 3)) if stress is None else stress.copy()
    eps = np.zeros((3, 3))
    E, nu = mat["youngs_modulus"], mat["poisson_ratio"]
    rows = [_sample(0.0, sig, eps, st)]
    t = 0.0
    for seg in segments:
        dt = seg["duration"] / seg["steps"]
        names = seg.get("stress_free", [])
        free = [AXES[k] for k in names]
        target = np.array([seg.get("held_stress", {}).get(k, 0.0) for k in names])
        L = np.array(seg["L"], dtype=float)
        for _ in range(seg["steps"]):
            new, st_new, L = _solve_step(model, prm, st, sig, L, free, dt, E, nu, target)
            sig, st = new, st_new
            D = 0.5 * (L + L.T)
            Wsp = 0.5 * (L - L.T)
            eps = eps + dt * (D + Wsp @ eps - eps @ Wsp)
            t += dt
            rows.append(_sample(t, sig, eps, st))
    return _dataset(rows, mat)


def _validated_material(material):
    case = {"geometry": {"lower": [0, 0, 0], "upper": [1, 1, 1], "spacing": 1.0},
            "material": copy.deepcopy(material), "time": {"end": 1.0}}
    validate(case, load_schema("case"))
    return case["material"]


def _solve_step(model, prm, st, sig, L, free, dt, E, nu, target=None):
    """One step; the ``free`` strain-rate components are iterated until their stress is
    ``target`` (default zero)."""
    target = np.zeros(len(free)) if target is None else target
    L = L.copy()
    out = np.empty((3, 3))
    work = np.empty((WORK_MATRICES, 3, 3))

    def residual(L):
        trial = st.copy()
        _update_stress(model, prm, trial, sig, L, dt, out, work)
        return np.array([out[a, b] for a, b in free]) - target, trial

    def shifted(L, dD):
        L = L.copy()
        for (a, b), d in zip(free, dD):
            L[a, b] += d
            if a != b:
                L[b, a] += d  # symmetric: the spin is unchanged
        return L

    for it in range(60):
        r, trial = residual(L)
        if not free:
            break
        scale = max(np.abs(out).max(), 1e-6 * E)  # an open crack carries ~0: round-off of the effective stress
        if np.abs(r).max() <= 1e-9 * scale:
            break
        # Newton-like correction with the elastic stiffness of the free components; after a
        # few iterations (plastic flow, where the elastic slope overshoots) a finite-difference
        # tangent
        jac = _elastic_block(free, E, nu) * dt
        if it >= 5:
            h = 1e-6 * max(np.abs(L).max(), 1e-12)
            jac = np.column_stack([(residual(shifted(L, h * np.eye(len(free))[k]))[0] - r) / h
                                   for k in range(len(free))])
        L = shifted(L, np.linalg.lstsq(jac, -r, rcond=None)[0])  # a fully open crack: a free component of no stiffness
    else:
        raise RuntimeError("material point: stress-free components did not converge")
    return out.copy(), trial, L


def _elastic_block(free, E, nu):
    """d sigma_f / d D_f of isotropic elasticity for the free components (times dt)."""
    G, _, lam = elastic_moduli(E, nu)
    C = np.zeros((len(free), len(free)))
    for r, (a, b) in enumerate(free):
        for c, (p, q) in enumerate(free):
            if a == b and p == q:
                C[r, c] = lam + (2 * G if a == p else 0.0)
            elif r == c:
                C[r, c] = 4 * G  # both L_ab and L_ba change: D_ab changes by d
    return C


def _sample(t, sig, eps, st):
    return (t, sig.copy(), st[S_SEFF:S_SEFF + 9].reshape(3, 3).copy(), eps.copy(), st[S_EPSP:S_EPSP + 9].reshape(3, 3).copy(), st[S_EVP],
            st[S_EQPS], st[S_DAMAGE:S_DAMAGE + 3].copy(), st[S_DIF_C], st[S_DIF_T], st[S_RATE],
            st[S_WP], st[S_WD], st[S_UNCONVERGED])


def _dataset(rows, mat):
    cols = list(zip(*rows))
    t = np.array(cols[0])
    tens = ("time", "i", "j")
    ds = xr.Dataset(
        {
            "stress": (tens, np.array(cols[1]), {"units": "Pa", "long_name": "Cauchy stress, tension positive"}),
            "effective_stress": (tens, np.array(cols[2]), {"units": "Pa", "long_name": "effective (undamaged) stress the plasticity acts on"}),
            "strain": (tens, np.array(cols[3]), {"units": "1", "long_name": "total strain: time integral of D, co-rotated"}),
            "plastic_strain": (tens, np.array(cols[4]), {"units": "1", "long_name": "plastic strain tensor"}),
            "volumetric_plastic_strain": ("time", np.array(cols[5]), {"units": "1", "long_name": "trace of the plastic strain"}),
            "equivalent_plastic_strain": ("time", np.array(cols[6]), {"units": "1", "long_name": "equivalent plastic strain (steel)"}),
            "damage": (("time", "crack"), np.array(cols[7]), {"units": "1", "long_name": "damage along the crack normals"}),
            "dif_compression": ("time", np.array(cols[8]), {"units": "1", "long_name": "compressive (steel: yield) dynamic increase factor"}),
            "dif_tension": ("time", np.array(cols[9]), {"units": "1", "long_name": "tensile dynamic increase factor"}),
            "strain_rate": ("time", np.array(cols[10]), {"units": "s-1", "long_name": "effective strain rate"}),
            "plastic_work": ("time", np.array(cols[11]), {"units": "J m-3", "long_name": "plastic work per unit volume"}),
            "damage_dissipation": ("time", np.array(cols[12]), {"units": "J m-3", "long_name": "damage dissipation per unit volume"}),
            "unconverged_returns": ("time", np.array(cols[13]), {"units": "1", "long_name": "steps whose return of "
                                    "the cracked point ended off its yield surfaces (cumulative)"}),
        },
        coords={"time": ("time", t, {"units": "s", "long_name": "time"})},
    )
    ds.attrs["material_model"] = mat["model"]
    return ds

