"""01: the cells of a team and their moments (the Python twin of cells.cpp).

Twenty agents in a 100 m square over a Gaussian density; every agent's limited cell (range 25 m),
its mass and centroid, and, with --plot FILE, the cells over the density's heat map.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/01_cells/cells.py --plot cells.png
"""
import sys

import numpy as np

import voroswarm as vs

domain = vs.Domain.square(100)
phi = vs.Density(uniform=0.01, gaussians=[vs.Gaussian((30, 60), sigma=15.0)])
i = np.arange(20)
p = np.stack([5.0 + 4.5 * i, 50.0 + 40.0 * ((i * 7) % 10 - 4.5) / 4.5], axis=1)  # a fixed zigzag
c = vs.cell_moments(p, domain, phi, range=25.0)
for k in range(len(p)):
    print(f"agent {k:2d} at ({p[k, 0]:6.2f}, {p[k, 1]:6.2f}): area {c.area[k]:9.3f} m², mass {c.mass[k]:9.5f}, "
          f"centroid ({c.centroid[k, 0]:7.3f}, {c.centroid[k, 1]:7.3f})")
print(f"total mass {c.mass.sum():.6f}")

if "--plot" in sys.argv:
    import matplotlib

    matplotlib.use("Agg")
    from voroswarm import plot

    ax = plot.cells(p, domain, phi, range=25.0, centroids=c.centroid)
    ax.figure.savefig(sys.argv[sys.argv.index("--plot") + 1], dpi=120)
