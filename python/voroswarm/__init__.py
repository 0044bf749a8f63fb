"""voroswarm: decentralized Voronoi coverage control for drone swarms.

The C++ library's bindings (``voroswarm._voroswarm``) under their C++ names, and
``voroswarm.plot`` for matplotlib figures. Units are SI throughout: metres, seconds, radians;
positions are NumPy arrays of shape (n, 2) in the world frame (x east, y north).

    import numpy as np, voroswarm as vs
    domain = vs.Domain.square(100)
    phi = vs.Density(uniform=0.0, gaussians=[vs.Gaussian((30, 60), sigma=15)])
    p = np.random.default_rng(1).uniform(0, 100, (50, 2))
    c = vs.cell_moments(p, domain, phi, range=20)   # c.mass, c.centroid, c.area
    m = vs.metrics(p, domain, phi, range=20)        # m.H, m.A, m.E, m.cvt_error
"""
from ._voroswarm import (  # noqa: F401
    ARC_PIECE,
    DOMAIN_EDGE,
    UNLIMITED_RANGE,
    Cell,
    CellMoments,
    CellSummaries,
    Density,
    Domain,
    Gaussian,
    GeodesicGaussian,
    LocalFrame,
    Metrics,
    Scenario,
    ScenarioError,
    Simulation,
    SphericalDensity,
    cell_moments,
    cells,
    load_scenario,
    metrics,
    moments,
    parse_scenario,
    run,
    scenario_reference,
    sphere_coverage,
    sphere_lloyd_step,
    triangulate,
    view,
)
from ._voroswarm import __doc__ as _extension_doc  # noqa: F401

__all__ = [
    "ARC_PIECE", "DOMAIN_EDGE", "UNLIMITED_RANGE", "Cell", "CellMoments", "CellSummaries", "Density", "Domain",
    "Gaussian", "LocalFrame", "Metrics", "Scenario", "ScenarioError", "Simulation", "cell_moments", "cells", "load_scenario",
    "metrics", "moments", "parse_scenario", "run", "scenario_reference", "lloyd_step", "GeodesicGaussian", "SphericalDensity",
    "sphere_coverage", "sphere_lloyd_step", "triangulate", "view",
]


def lloyd_step(positions, domain, density, range=UNLIMITED_RANGE, gain=1.0, threads=1):
    """One synchronous Lloyd step of the whole team (thesis eq. 2.8 with unit time): each agent
    moves ``gain`` of the way to its limited cell's centroid. Returns the new (n, 2) positions."""
    import numpy as np

    p = np.asarray(positions, dtype=float)
    c = cell_moments(p, domain, density, range=range, threads=threads)
    return p + gain * (c.centroid - p)
