"""Benchmark: time steps of a 3-D elastic block of ~20,000 particles striking a rigid wall."""

import time

import numba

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
