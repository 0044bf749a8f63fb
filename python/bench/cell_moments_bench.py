"""The Python batch call against the same call from C++: voroswarm.cell_moments on 10⁵ agents,
the workload of bench/coverage_bench.cpp's BM_SummarizeTeamCells (a square of side 10·√n m, four
Gaussians of σ = side/8, range 8 m, uniform random positions). Prints the fastest of the
repetitions in milliseconds; bench/python_batch_compare.sh runs both in alternation.

    PYTHONPATH=build/release/python /usr/bin/python3 python/bench/cell_moments_bench.py
"""
import math
import sys
import time

import numpy as np

import voroswarm as vs


def main(n=100_000, repetitions=7):
    side = 10.0 * math.sqrt(n)
    domain = vs.Domain.square(side)
    sigma = side / 8.0
    means = [(0.25, 0.25), (0.75, 0.3), (0.5, 0.75), (0.2, 0.7)]
    density = vs.Density(uniform=0.0, gaussians=[vs.Gaussian((side * x, side * y), sigma) for x, y in means])
    positions = np.random.default_rng(42).uniform(0.0, side, (n, 2))
    times = []
    for _ in range(repetitions):
        start = time.perf_counter()
        vs.cell_moments(positions, domain, density, range=8.0)
        times.append(time.perf_counter() - start)
    print(f"python cell_moments n={n}: {1e3 * min(times):.1f} ms (fastest of {repetitions})")


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:]))
