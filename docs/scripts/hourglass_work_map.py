"""Where the hourglass control holds its energy: re-runs an impact case to a time (its peak)
and sums the work of the hourglass forces on each particle, sum over steps of f_hg . v dt (a
pair's work is split between its two particles, so single particles may show either sign;
regions are the meaningful sums), by distance from mid-span and third of the depth; the
viscous forces' work beside it. Run from the repository root on a study's case file:
`python docs/scripts/hourglass_work_map.py results/cases/S1616/H0.15m_dx25mm.yaml 0.0078`."""

import sys

import numpy as np

from sphrc.config import load_yaml
from sphrc.impact import ImpactSimulation, resolve_case_paths

BANDS = ((0.0, 0.1), (0.1, 0.2), (0.2, 0.4), (0.4, 0.6), (0.6, 0.75), (0.75, 0.9))  # m from mid-span


def work_to(case_file, end):
    """Per-particle work of the hourglass and viscous forces (J, absorbed positive) to ``end``."""
    sim = ImpactSimulation(resolve_case_paths(load_yaml(case_file), case_file))
    p = sim.particles
    hg, av = np.zeros(len(p.mass)), np.zeros(len(p.mass))
    while sim.time < end:
        sim.step()
        hg -= (p.f_hg * p.v).sum(axis=1) * sim.dt
        av -= (p.f_av * p.v).sum(axis=1) * sim.dt
    return p.X, hg, av


def main(case_file, end):
    X, hg, av = work_to(case_file, float(end))
    x, z = np.abs(X[:, 0]), X[:, 2]
    depth = z.max() + z.min()  # the lattice's first layer lies half a spacing above the soffit
    print(f"hourglass work {hg.sum():.3f} J, viscous work {av.sum():.3f} J (the modelled part)")
    print("| x from mid-span (m) | hourglass (%) | top / middle / bottom third (%) | viscosity (%) |")
    print("|---|---|---|---|")
    for lo, hi in BANDS:
        band = (x >= lo) & (x < hi)
        thirds = [band & (z > 2 * depth / 3), band & (z <= 2 * depth / 3) & (z > depth / 3), band & (z <= depth / 3)]
        parts = " / ".join(f"{100 * hg[m].sum() / hg.sum():.1f}" for m in thirds)
        print(f"| {lo:.2f}-{hi:.2f} | {100 * hg[band].sum() / hg.sum():.1f} | {parts} | {100 * av[band].sum() / av.sum():.1f} |")


if __name__ == "__main__":
    main(*sys.argv[1:3])
