"""02: Lloyd's algorithm (thesis eq. 2.8) with full knowledge (the Python twin of lloyd.cpp).

Sixteen agents over two Gaussians move to their cells' centroids, forty synchronous steps; H and
E_CVT every ten.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/02_lloyd/lloyd.py
"""
import numpy as np

import voroswarm as vs

domain = vs.Domain.square(60)
phi = vs.Density(uniform=0.0, gaussians=[vs.Gaussian((20, 40), 8.0), vs.Gaussian((45, 15), 6.0, 0.5)])
i = np.arange(16)
p = np.stack([28.0 + i % 4, 28.0 + i // 4], axis=1).astype(float)  # a tight block in the middle
for step in range(41):
    m = vs.metrics(p, domain, phi)
    if step % 10 == 0:
        print(f"step {step:2d}: H {m.H:.6e}, cvt_error {m.cvt_error:.6f} m")
    p = m.cells.centroid.copy()  # gain 1: onto the centroid
