import copy
import os
import sys
from pathlib import Path

import numba
import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parent))

from references import STEEL, free_free_mode  # noqa: E402
from snakemake_runs import copy_workflow, snakemake  # noqa: E402


@pytest.fixture(scope="session")
def ci_study(tmp_path_factory):
    """The CI study run once through the CI profile (about five minutes on 2 cores, the numba
    cache cold). Tests using it are in the xdist group "ci_study", so one worker runs them all."""
    path = copy_workflow(tmp_path_factory.mktemp("ci-study"))
    out = snakemake("--profile", "workflow/profiles/ci", cwd=path, timeout=1200)
    assert out.returncode == 0, out.stdout[-5000:] + out.stderr[-5000:]
    return path


def beam_case(n, length_ratio=10, depth=0.02, end_periods=1.0, period=1e-3, speed=0.05,
              symmetric=False, output_per_period=200):
    """A free-free square steel beam, n particles through the depth, along x.

    With ``symmetric`` only the quarter x >= L/2, y >= 0 is modelled, with symmetry planes at
    x = L/2 and y = 0."""
    dx = depth / n
    L = length_ratio * depth
    lower = [L / 2 if symmetric else 0.0, 0.0 if symmetric else -depth / 2, -depth / 2]
    case = {
        "name": f"free-free-beam-n{n}",
        "geometry": {"lower": lower, "upper": [L, depth / 2, depth / 2], "spacing": dx},
        "material": copy.deepcopy(STEEL),
        "symmetry": {"x": L / 2, "y": 0.0} if symmetric else {},
        "probes": {"mid": [L / 2, 0.0, 0.0], "end": [L, 0.0, 0.0]},
        "solver": {"artificial_viscosity": {"alpha": 0.0, "beta": 0.0}},
        "time": {"end": end_periods * period, "output_interval": period / output_per_period},
    }
    return case, L, speed


def excite_first_mode(sim, L, speed):
    """Initial velocity field v_z = speed * phi(x / L) of the first free-free mode."""
    X = sim.particles.X
    sim.particles.v[:, 2] = speed * free_free_mode(X[:, 0] / L) / free_free_mode(0.5)


@pytest.fixture
def steel():
    return copy.deepcopy(STEEL)


def relative_midspan_deflection(ds):
    """Mid-span deflection relative to the beam end (removes rigid-body drift), m."""
    w = ds.probe_displacement.sel(component="z")
    return (w.sel(probe="mid") - w.sel(probe="end")).values


np.set_printoptions(precision=5)

# pytest-xdist runs one worker per core: give each worker one numba thread so the workers do
# not oversubscribe the cores
if os.environ.get("PYTEST_XDIST_WORKER"):
    numba.set_num_threads(1)
