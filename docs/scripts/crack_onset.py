"""When and where the concrete first cracks after the weight touches the beam: re-runs an impact
case to ``after`` seconds past the first contact and records, for each particle whose crack
frame is fixed, the time since contact, its position and the first crack normal n (the
direction of the largest principal effective stress at cracking, model-assumptions §3), with
that stress over the static f_t (so the tensile DIF in force then). Cracks are classed by n:
flexural (|n_x| > 0.9, a crack across the beam), splitting (|n_x| < 0.3, a crack along the
beam) or inclined. Run from the repository root on a study's case file:
`python docs/scripts/crack_onset.py results/validation/cases/Chalmers-10kg/H2.5m_dx10mm.yaml 4e-4`."""

import sys

import numpy as np

from sphrc.config import load_yaml
from sphrc.impact import ImpactSimulation, resolve_case_paths
from sphrc.state import MODEL_CODES, P_FT, S_CRACKED, S_SEFF

WINDOWS = (0.0, 25e-6, 50e-6, 100e-6, 200e-6, 400e-6, np.inf)  # s after the first contact


def onsets(case_file, after):
    """Per newly cracked particle: (time since contact, X, n, largest effective stress / f_t)."""
    sim = ImpactSimulation(resolve_case_paths(load_yaml(case_file), case_file))
    p = sim.particles
    table = sim.assembly.materials
    concrete = table.model[p.material] == MODEL_CODES["concrete"]
    cracked = p.state[:, S_CRACKED] > 0.0
    contact, rows = None, []
    while contact is None or sim.time < contact + after:
        sim.step()
        if contact is None and np.any(p.f_contact[:, 2] < 0.0):
            contact = sim.time
        new = np.flatnonzero((p.state[:, S_CRACKED] > 0.0) & ~cracked & concrete)
        cracked[new] = True
        for i in new:
            w, v = np.linalg.eigh(p.state[i, S_SEFF:S_SEFF + 9].reshape(3, 3))
            ft = table.params[p.material[i], P_FT]
            rows.append((sim.time, *p.X[i], *v[:, -1], w[-1] / ft))
    rows = np.array(rows).reshape(-1, 8)
    rows[:, 0] -= contact
    return rows, p.X[concrete], sim.model.spec["depth"]


def main(case_file, after):
    rows, Xc, depth = onsets(case_file, float(after))
    near = np.abs(Xc[:, 0]) < depth / 2  # the concrete within half a depth of mid-span
    print(f"{near.sum()} concrete particles within {1e3 * depth / 2:.0f} mm of mid-span (quarter model)")
    print("| after contact (us) | cracked near mid-span (cumulative, %) | new: flexural / splitting / inclined"
          " | new in the top / middle / bottom third | largest effective stress at cracking / f_t |")
    print("|---|---|---|---|---|")
    t, X, n, ratio = rows[:, 0], rows[:, 1:4], rows[:, 4:7], rows[:, 7]
    mid = np.abs(X[:, 0]) < depth / 2
    print(f"cracked before the first contact (not in the windows): {(t < 0).sum()}, of them near mid-span: "
          f"{(mid & (t < 0)).sum()}")
    for lo, hi in zip(WINDOWS[:-1], WINDOWS[1:]):
        sel = mid & (t >= lo) & (t < hi)
        if not sel.any() and lo > t.max():
            break
        nx = np.abs(n[sel, 0])
        z = X[sel, 2] / depth
        share = 100 * (mid & (t < hi)).sum() / near.sum()
        stress = f"{ratio[sel].min():.2f}-{ratio[sel].max():.2f}" if sel.any() else "-"
        print(f"| {1e6 * lo:.0f}-{1e6 * hi:.0f} | {share:.0f} | {(nx > 0.9).sum()} / {(nx < 0.3).sum()} / "
              f"{((nx >= 0.3) & (nx <= 0.9)).sum()} | {(z > 2 / 3).sum()} / {((z <= 2 / 3) & (z > 1 / 3)).sum()} / "
              f"{(z <= 1 / 3).sum()} | {stress} |")


if __name__ == "__main__":
    main(*sys.argv[1:3])
