"""Benchmarks: time steps of a 3-D elastic block of ~20,000 particles striking a rigid wall, and
a 10,000-drop 2DOF design sweep."""

import time

import numba
import numpy as np

from .simulation import Simulation


MATERIALS = {
    "elastic": {"density": 2400.0, "youngs_modulus": 3.0e10, "poisson_ratio": 0.2},
    "concrete": {"model": "concrete", "compressive_strength": 42e6},
}


def benchmark_case(spacing=0.005, nx=40, ny=25, nz=20, material="elastic"):
    """A block (nx x ny x nz particles) moving at 1 m/s onto a rigid wall."""
    return {
        "name": "benchmark-block",
        "geometry": {"lower": [0, 0, 0], "upper": [nx * spacing, ny * spacing, nz * spacing],
                     "spacing": spacing},
        "material": dict(MATERIALS[material]),
        "initial_velocity": [0.0, 0.0, -1.0],
        "walls": [{"point": [0, 0, 0], "normal": [0, 0, 1]}],
        "time": {"end": 1.0, "output_interval": 1.0},
    }


def run_benchmark(spacing=0.005, seconds=10.0, material="elastic", printer=print):
    """Print particles, neighbours, steps/s, particle-steps/s and pair-interactions/s."""
    sim = Simulation(benchmark_case(spacing, material=material))
    sim.step()  # compile and warm up
    n, pairs = sim.particles.n, sim.nl.pairs
    steps = 0
    t0 = time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        sim.step()
        steps += 1
    el = time.perf_counter() - t0
    rate = steps / el
    result = {"particles": n, "neighbours_per_particle": pairs / n, "steps_per_s": rate,
              "particle_steps_per_s": n * rate, "pair_interactions_per_s": pairs * rate,
              "threads": numba.get_num_threads()}
    printer(f"material                 {material}")
    printer(f"particles                {n}")
    printer(f"neighbours per particle  {pairs / n:.1f}")
    printer(f"numba threads            {result['threads']}")
    printer(f"steps/s                  {rate:.1f}")
    printer(f"particle-steps/s         {n * rate / 1e6:.2f} million")
    printer(f"pair-interactions/s      {pairs * rate / 1e6:.1f} million (whole time step)")
    return result


def run_reduced_benchmark(specimen="resources/specimens/S1616.yaml", materials="resources/materials.yaml",
                          cases=10_000, figure=None, printer=print):
    """Time a 2DOF design sweep of ``cases`` drops (sqrt(cases) masses x speeds) of a specimen,
    after a compiling warm-up; optionally draw its design chart (no SPH runs or tests on it)."""
    from .config import load_yaml, standard_gravity
    from .reduced import design_sweep
    from .specimen import load_specimen

    spec, mats = load_specimen(specimen), load_yaml(materials)["materials"]
    side = int(round(np.sqrt(cases)))
    chart = {"mass_range": [0.1, 2.0], "speed_range": [1.0, 10.0]}
    chart = {**chart, "gravity": standard_gravity()}
    design_sweep(spec, mats, {}, points=[2, 2], **chart)  # compile
    t0 = time.perf_counter()
    ds = design_sweep(spec, mats, {}, points=[side, side], **chart)
    el = time.perf_counter() - t0
    printer(f"2DOF sweep               {spec['name']}, {side * side} drops, {numba.get_num_threads()} threads")
    printer(f"wall time                {el:.2f} s ({side * side / el:.0f} drops/s)")
    if figure:
        from .study_plots import plot_design_chart

        plot_design_chart(ds, None, None, figure, str(figure).rsplit(".", 1)[0] + ".pdf")
    return {"drops": side * side, "seconds": el}
