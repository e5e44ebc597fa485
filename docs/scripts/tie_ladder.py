"""The reinforced tie of tests/test_reinforced_tie.py, 0.6 m half length, at four spacings:
crack positions, member elongation and the figure docs/figures/tie_cracks_and_tension_stiffening.png.
Run from the repository root: `python docs/scripts/tie_ladder.py` (about 10 minutes, one core)."""

import sys
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests"))
from test_reinforced_tie import AS, CONCRETE, ES, FY, SIDE, pulled_tie  # noqa: E402

from sphrc.config import check_material  # noqa: E402

HALF = 0.6
concrete = check_material(dict(CONCRETE))
ft, n = concrete["tensile_strength"], ES / concrete["youngs_modulus"]
rho = AS / (SIDE ** 2 - AS)
stiffening = ft * (1 + n * rho) / (rho * ES) * HALF  # elongation deficit at beta = 1

fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
N = np.linspace(0, 0.95 * AS * FY, 50)
a1.plot(1e3 * N / (ES * AS) * HALF, N / 1e3, "k-", lw=1, label="bare bar N L / (E_s A_s)")
for beta, ls in ((0.4, ":"), (0.6, "--")):
    a1.plot(1e3 * (N / (ES * AS) * HALF - beta * stiffening), N / 1e3, "k" + ls, lw=1,
            label=f"with tension stiffening, beta = {beta}")
print("| dx (mm) | cracks in the half tie | mean spacing (mm) | elongation at 0.3 / 0.6 / 0.9 A_s f_y (mm) | beta at 0.6 / 0.9 A_s f_y | largest layer opening (mm) |")
print("|---|---|---|---|---|---|")
for k, dx in enumerate((0.025, 0.01875, 0.0125, 0.009375)):
    rows, cracks, (x, w), sim = pulled_tie(dx, half_length=HALF)
    rising = np.maximum.accumulate(rows[:, 1])
    el = np.array([rows[np.argmax(rising >= f * AS * FY), 0] for f in (0.3, 0.6, 0.9)])
    beta = (np.array([0.6, 0.9]) * AS * FY * HALF / (ES * AS) - el[1:]) / stiffening
    print(f"| {dx * 1e3:g} | {cracks.size} | {np.diff(cracks).mean() * 1e3:.0f} | "
          f"{' / '.join(f'{e * 1e3:.3f}' for e in el)} | {beta[0]:.2f} / {beta[1]:.2f} | {w.max() * 1e3:.3f} |", flush=True)
    a1.plot(rows[:, 0] * 1e3, rows[:, 1] / 1e3, color=f"C{k}", lw=1.2, label=f"SPH, dx = {dx * 1e3:g} mm")
    a2.plot(x * 1e3, w * 1e3, "-o", ms=2.5, color=f"C{k}", lw=1, label=f"dx = {dx * 1e3:g} mm")
a1.set_xlim(0, 1.2)
a1.set_ylim(0, 90)
a1.set_xlabel("elongation of the half tie (mm)")
a1.set_ylabel("member force (kN)")
a1.set_title("RC tie 150 x 75 mm, 2 D16 (S1616's tension chord), quarter model", fontsize=9)
a1.legend(fontsize=7, loc="lower right")
a1.grid(alpha=0.3)
a2.set_xlabel("distance from the tie's mid-length (mm)")
a2.set_ylabel("mean crack opening of a particle layer (mm)")
a2.set_title("cracks at 0.95 A_s f_y", fontsize=9)
a2.legend(fontsize=7)
a2.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(ROOT / "docs/figures/tie_cracks_and_tension_stiffening.png", dpi=130)
