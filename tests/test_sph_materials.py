"""The material models inside the SPH loop: quasi-static uniaxial tests of a block."""

import numpy as np
import pytest

from sphrc.dif import compression_dif
from sphrc.simulation import Simulation
from sphrc.state import S_DAMAGE, S_DIF_C

pytestmark = pytest.mark.slow  # compressed cube and steel bar runs

FC = 42e6


def compressed_cube(material, rate, strain, n=6, dx=0.01):
    """One eighth of a cube (three symmetry planes = frictionless rollers) compressed along z
    by the top particle layer moving at rate * height; lateral faces free. Returns the
    history of the mean axial stress and mean von Mises stress of the particles away from
    the loading layer (the driven layer and the one below carry the one-sided boundary
    stresses of the platen, as in a laboratory test one measures away from it), and the share
    of those particles with a crack past d = 0.5 (any direction)."""
    H = n * dx
    case = {
        "geometry": {"lower": [0, 0, 0], "upper": [H, H, H], "spacing": dx},
        "material": material,
        "symmetry": {"x": 0.0, "y": 0.0, "z": 0.0},
        "fixed": [{"lower": [0, 0, H - dx], "upper": [H, H, H], "velocity": [None, None, -rate * H]}],
        "time": {"end": strain / rate, "output_interval": strain / rate},
        # hourglass control off: its elastic stiffness resists plastic flow (at the default
        # alpha = 1 the cube peaks 19 % above f'c and the steel's axial plateau lies 5 % above
        # f_y, a known limit of the control, docs/method.md and results.md, "Where the
        # hourglass control works"); these tests check the material models.
        # The paper's artificial viscosity (alpha = 1) damps the block's ringing at 10/s; at the
        # default 0.3 the cube cracks laterally a little earlier: peak 0.943 f'c (-5.7 %) and
        # a rate ratio 3.9 % above CDIF, against 0.973 f'c and within 2 % here
        "solver": {"hourglass_coefficient": 0.0, "artificial_viscosity": {"alpha": 1.0, "beta": 2.0}},
    }
    sim = Simulation(case)
    away = sim.particles.X[:, 2] < H - 2 * dx
    axial, mises, split = [], [], []
    while sim.time < strain / rate:
        sim.step()
        split.append((sim.particles.state[away, S_DAMAGE:S_DAMAGE + 3].max(axis=1) > 0.5).mean())
        s = sim.particles.stress[away]
        dev = s - np.trace(s, axis1=1, axis2=2)[:, None, None] / 3 * np.eye(3)
        axial.append(s[:, 2, 2].mean())
        mises.append(np.sqrt(1.5 * (dev ** 2).sum(axis=(1, 2))).mean())
    sim.record()
    return np.array(axial), np.array(mises), np.array(split), sim


@pytest.fixture(scope="module")
def concrete_peaks():
    out = {}
    for rates_on in (False, True):
        mat = {"model": "concrete", "compressive_strength": FC,
               "rate_effects": {"compression": rates_on, "tension": rates_on}}
        axial, _, split, sim = compressed_cube(mat, 10.0, 0.004)
        assert np.isfinite(sim.particles.stress).all()
        out[rates_on] = -axial.min()
        out[("before splitting", rates_on)] = -axial[split < 0.5].min()
        out[("end", rates_on)] = -axial[-1]
        out[("split", rates_on)] = split[-1]
        out[("cdif", rates_on)] = sim.particles.state[:, S_DIF_C].mean()
        out[("history", rates_on)] = sim.history.to_dataset()
    return out


def test_concrete_cube_peak_is_fc(concrete_peaks):
    # reference: uniaxial compressive strength f'c, loaded at 10/s (about 25 wave transits to
    # the peak, so inertia is small). Tolerance 5 %: unlike a uniform material point, the
    # block's dilatant (associative DP) flow is non-uniform, so some particles crack laterally
    # (damage up to 0.7, like splitting in a cylinder test); measured peak 0.972 f'c.
    assert abs(concrete_peaks[False] / FC - 1) < 0.05


def test_concrete_cube_rate_effect_is_cdif(concrete_peaks):
    # reference: with rate effects on, the strength scales by CDIF at the applied 10/s
    # (eq. 14: 1.4297); the ratio of the two peaks removes the block effects. Tolerance 2 %.
    # Measured 0.994 of CDIF. The block splits past its peak (90 % of the particles cracked
    # past d = 0.5 by 0.4 % strain). Until 2026-12-22 the CDIF took the largest |principal
    # rate|, there the splitting's lateral opening (median 39/s), so the split block hardened
    # again to 1.46 f'c, above its 1.39 f'c peak, its particles' CDIF averaging 1.66; now it
    # softens after its peak like the rate-free block, and the CDIF it applies stays that of the
    # compression (mean over the block 0.985 of CDIF(10/s) at the end; tolerance 3 %, the rate
    # of compression varying from particle to particle once the block has split).
    cdif = float(compression_dif(10.0, 42.0))
    assert abs(concrete_peaks[True] / concrete_peaks[False] / cdif - 1) < 0.02
    # the same ratio read before the block splits (fewer than half of its particles past
    # d = 0.5), as a cylinder's strength is; tolerance 2 %, measured 0.994
    ratio = concrete_peaks[("before splitting", True)] / concrete_peaks[("before splitting", False)]
    assert abs(ratio / cdif - 1) < 0.02
    assert concrete_peaks[("split", True)] > 0.5  # the check below is of a split block
    assert concrete_peaks[("end", True)] < concrete_peaks[True]
    assert abs(concrete_peaks[("cdif", True)] / cdif - 1) < 0.03


def test_steel_block_yields_at_fy():
    # reference: von Mises plasticity without hardening: on the plateau the equivalent stress
    # is f_y (rates off); tolerance 1 %. The axial stress is within 3 % of f_y (the roller
    # planes and the platen leave a small lateral stress).
    mat = {"model": "steel", "density": 7850.0, "youngs_modulus": 2e11, "poisson_ratio": 0.3,
           "yield_strength": 426e6, "hardening_modulus": 0.0, "fracture_strain": 0.2,
           "rate_effects": {"yield": False}}
    axial, mises, _, _ = compressed_cube(mat, 10.0, 0.006)
    assert abs(mises[-20:].mean() / 426e6 - 1) < 0.01
    assert abs(-axial[-20:].mean() / 426e6 - 1) < 0.03


def test_energy_balance_with_crushing_and_cracking(concrete_peaks):
    # reference: work of the platen = kinetic + internal energy (elastic, plastic, damage);
    # the balance error stays below 1 % of the platen work (trapezoidal work integration).
    ds = concrete_peaks[("history", False)]
    w = float(ds.boundary_work[-1])
    assert w > 0
    assert abs(float(ds.energy_error[-1])) < 0.01 * w
    # the dissipation is real: plastic work and damage dissipation are both positive and
    # together below the internal energy
    assert float(ds.plastic_work[-1]) > 0 and float(ds.damage_dissipation[-1]) > 0
    assert float(ds.plastic_work[-1] + ds.damage_dissipation[-1]) < float(ds.internal_energy[-1])
