"""Fibre section analysis of a rectangular RC section (plane sections, perfect bond).

Uniaxial laws from the same material parameters as the SPH models:
* concrete: linear (E_c) in compression up to f'c, then perfectly plastic (the Drucker-Prager
  model's uniaxial response) until the crushing strain eps_cu; linear in tension up to f_t,
  then zero (cracked);
* steel: linear (E_s) to f_y, then linear hardening H.
Each bar layer displaces its own area of concrete. For a curvature kappa the top-fibre strain is found from axial equilibrium (bisection). The
cracking moment is the moment when the extreme tension fibre reaches f_t, the yield moment
when the first tension bar reaches f_y, and the ultimate (plastic) moment the largest moment
up to eps_cu at the compressed face. For a simply supported beam of span L loaded at
mid-span the static collapse load is 4 M_p / L.
"""

from dataclasses import dataclass, field

import numpy as np


@dataclass
class BarLayer:
    area: float  # total steel area of the layer, m^2
    depth: float  # depth of the bar axes below the compressed (top) face, m
    fy: float
    E: float = 2.0e11
    H: float = 0.0

    def stress(self, eps):
        ey = self.fy / self.E
        plastic = np.abs(eps) > ey
        s = self.E * eps
        s[plastic] = np.sign(eps[plastic]) * (self.fy + self.H * (np.abs(eps[plastic]) - ey))
        return s


@dataclass
class Section:
    width: float
    depth: float
    fc: float
    ft: float
    Ec: float
    layers: list = field(default_factory=list)
    eps_cu: float = 0.0035
    fibres: int = 400

    def concrete_stress(self, eps):
        s = np.where(eps < 0, np.maximum(self.Ec * eps, -self.fc), self.Ec * eps)
        return np.where(eps > self.ft / self.Ec, 0.0, s)

    def forces(self, eps_top, kappa):
        """Axial force (N, tension positive) and moment about the top face for a strain field
        eps(y) = eps_top + kappa y, y measured down from the top (sagging: kappa > 0)."""
        dy = self.depth / self.fibres
        y = (np.arange(self.fibres) + 0.5) * dy
        sc = self.concrete_stress(eps_top + kappa * y) * self.width * dy
        N = sc.sum()
        M = (sc * y).sum()
        for layer in self.layers:  # the bar displaces its area of concrete
            eps = np.array([eps_top + kappa * layer.depth])
            f = (layer.stress(eps)[0] - self.concrete_stress(eps)[0]) * layer.area
            N += f
            M += f * layer.depth
        return N, M

    def moment(self, kappa):
        """(M, eps_top) at curvature kappa with zero axial force; M is the sagging moment.

        N(eps_top) increases monotonically, so bisection on a bracket that certainly holds the
        neutral axis within the section converges (60 halvings: round-off)."""
        lo, hi = -(kappa * self.depth + 0.01), 0.01
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            if self.forces(mid, kappa)[0] > 0:
                hi = mid
            else:
                lo = mid
        eps_top = 0.5 * (lo + hi)
        return self.forces(eps_top, kappa)[1], eps_top  # N = 0: M about any axis

    def capacities(self, span=None, points=600):
        """Cracking, yield and ultimate moments (N m) and their curvatures; with ``span`` also
        the collapse load 4 M_u / span. Events are interpolated between sweep points."""
        bottom = max(self.layers, key=lambda layer: layer.depth)
        kappas = np.geomspace(1e-7, 50 * self.eps_cu / self.depth, points)
        M, top = np.array([self.moment(k) for k in kappas]).T
        res = {}
        for name, measure, limit in (
                ("cr", top + kappas * self.depth, self.ft / self.Ec),
                ("y", top + kappas * bottom.depth, bottom.fy / bottom.E)):
            k = int(np.argmax(measure >= limit))
            w = (limit - measure[k - 1]) / (measure[k] - measure[k - 1])
            res[f"M_{name}"] = M[k - 1] + w * (M[k] - M[k - 1])
            res[f"kappa_{name}"] = kappas[k - 1] + w * (kappas[k] - kappas[k - 1])
        valid = top > -self.eps_cu
        k = int(np.argmax(np.where(valid, M, -np.inf)))
        res["M_u"], res["kappa_u"] = M[k], kappas[k]
        if span is not None:
            res["P_collapse"] = 4 * res["M_u"] / span
        return res


def specimen_section(spec, materials):
    """The section of a validated specimen with its materials (resources/materials.yaml), compressed
    at the top face (sagging under the striker)."""
    from .config import check_material
    from .rebar import bar_section

    conc = check_material(dict(materials[spec["concrete"]]))
    layers = []
    for n, layer in enumerate(spec["longitudinal_bars"]):
        steel = check_material(dict(materials[layer.get("material", layer.get("size"))]))
        depth = layer["axis_depth"] if layer["face"] == "top" else spec["depth"] - layer["axis_depth"]
        area = bar_section(layer, f"longitudinal_bars.{n}")[2]
        layers.append(BarLayer(layer["count"] * area, depth, steel["yield_strength"],
                               steel["youngs_modulus"], steel["hardening_modulus"]))
    return Section(spec["width"], spec["depth"], conc["compressive_strength"], conc["tensile_strength"],
                   conc["youngs_modulus"], layers)


def rigid_plastic_estimate(spec, materials, drop_height, g):
    """Section capacities of a specimen, its static collapse load 4 M_p / span and the
    rigid-plastic peak deflection m g H / P_collapse of the drop (model-assumptions §7); g in m/s^2."""
    res = specimen_section(spec, materials).capacities(span=spec["span"])
    res["drop_energy"] = spec["striker"]["mass"] * g * drop_height
    res["rigid_plastic_deflection"] = res["drop_energy"] / res["P_collapse"]
    return res
