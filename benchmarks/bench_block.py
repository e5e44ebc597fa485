"""Benchmark of a whole SPH time step (see sphrc.bench); run: python benchmarks/bench_elastic_block.py"""

import argparse

import numba

from sphrc.bench import run_benchmark

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--threads", type=int, default=numba.config.NUMBA_NUM_THREADS)
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--material", choices=["elastic", "concrete"], default="elastic")
    args = ap.parse_args()
    numba.set_num_threads(args.threads)
    run_benchmark(seconds=args.seconds, material=args.material)
