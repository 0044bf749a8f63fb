"""Spherical Voronoi cells of n uniform random sites on the whole sphere: voroswarm's team cells
(with each cell's exact area and first moment, through voroswarm.sphere_coverage) against SciPy's
SphericalVoronoi with its regions sorted and their areas, side by side on the same sites.

    PYTHONPATH=build/release/python taskset -c 1 /usr/bin/python3 python/bench/sphere_scipy_compare.py [n ...]
"""
import sys
import time

import numpy as np
from scipy.spatial import SphericalVoronoi

import voroswarm


def sites(n: int) -> np.ndarray:
    p = np.random.default_rng(n).normal(size=(n, 3))
    return p / np.linalg.norm(p, axis=1, keepdims=True)


def best_of(runs: int, f) -> float:
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def main() -> None:
    sizes = [int(a) for a in sys.argv[1:]] or [1000, 10000, 100000, 1000000]
    print(f"{'n':>8} {'voroswarm [s]':>14} {'scipy [s]':>10} {'scipy / voroswarm':>18}  total area (4π = 12.566)")
    for n in sizes:
        p = sites(n)
        runs = 5 if n <= 10000 else 2 if n <= 100000 else 1
        ours = best_of(runs, lambda: voroswarm.sphere_coverage(p))
        mass = voroswarm.sphere_coverage(p)["mass"]  # uniform density: each cell's area

        def scipy_cells():
            v = SphericalVoronoi(p, radius=1.0, center=np.zeros(3), threshold=1e-12)  # 10⁶ random sites come closer than its 1e-6
            v.sort_vertices_of_regions()
            return v.calculate_areas()

        theirs = best_of(runs, scipy_cells)
        print(f"{n:>8} {ours:>14.4f} {theirs:>10.4f} {theirs / ours:>18.1f}  {mass.sum():.9f} / {scipy_cells().sum():.9f}")


if __name__ == "__main__":
    main()
