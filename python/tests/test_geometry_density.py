"""Cells and moments from NumPy arrays against independent values: closed forms, and a brute-force
assignment of grid points to their nearest agent."""
import math

import numpy as np
import pytest

import voroswarm as vs


def test_four_agents_at_the_quadrant_centres_split_the_square_in_four():
    d = vs.Domain.square(10)
    p = np.array([[2.5, 2.5], [7.5, 2.5], [2.5, 7.5], [7.5, 7.5]])
    cells = vs.cells(p, d)
    assert len(cells) == 4
    for k, cell in enumerate(cells):
        v = cell.vertices
        area = 0.5 * abs(np.dot(v[:, 0], np.roll(v[:, 1], -1)) - np.dot(v[:, 1], np.roll(v[:, 0], -1)))
        assert area == pytest.approx(25.0, abs=1e-12)
        assert cell.center == (p[k, 0], p[k, 1])
        assert set(cell.labels) <= {vs.DOMAIN_EDGE, 0, 1, 2, 3} - {k}
    c = vs.cell_moments(p, d, vs.Density(uniform=1.0))
    np.testing.assert_allclose(c.area, 25.0, atol=1e-12)
    np.testing.assert_allclose(c.centroid, p, atol=1e-12)


def test_a_lone_agent_with_a_small_range_covers_a_disk():
    d = vs.Domain.square(100)
    c = vs.cell_moments(np.array([[50.0, 50.0]]), d, vs.Density(uniform=2.0), range=10.0)
    assert c.area[0] == pytest.approx(math.pi * 100.0, rel=1e-13)
    assert c.mass[0] == pytest.approx(2.0 * math.pi * 100.0, rel=1e-13)
    cell = vs.cells(np.array([[50.0, 50.0]]), d, 10.0)[0]
    assert cell.full_disk
    outline = cell.outline(max_step=0.01)
    np.testing.assert_allclose(np.hypot(outline[:, 0] - 50, outline[:, 1] - 50), 10.0, rtol=1e-14)


def test_gaussian_moments_match_a_brute_force_grid():
    rng = np.random.default_rng(7)
    d = vs.Domain.square(100)
    phi = vs.Density(uniform=0.05, gaussians=[vs.Gaussian((30, 60), 12.0, 1.0), vs.Gaussian((70, 30), 8.0, 0.5)])
    p = rng.uniform(0, 100, (12, 2))
    c = vs.cell_moments(p, d, phi)
    # Midpoints of a 0.1 m grid, each given to its nearest agent.
    h = 0.1
    xs = np.arange(h / 2, 100, h)
    gx, gy = np.meshgrid(xs, xs)
    q = np.stack([gx.ravel(), gy.ravel()], axis=1)
    w = phi(np.ascontiguousarray(q)) * h * h
    owner = np.argmin(((q[:, None, :] - p[None, :, :]) ** 2).sum(axis=2), axis=1)
    mass = np.bincount(owner, weights=w, minlength=len(p))
    first = np.stack([np.bincount(owner, weights=w * q[:, k], minlength=len(p)) for k in range(2)], axis=1)
    np.testing.assert_allclose(c.mass, mass, rtol=2e-3)
    np.testing.assert_allclose(c.centroid, first / mass[:, None], atol=0.05)
    np.testing.assert_allclose(c.mass.sum(), w.sum(), rtol=1e-6)


def test_the_batch_call_agrees_with_each_cells_moments_and_the_observer():
    rng = np.random.default_rng(3)
    d = vs.Domain.rectangle(-20, 0, 80, 50)
    phi = vs.Density(uniform=0.0, gaussians=[vs.Gaussian((10, 20), 9.0)])
    p = rng.uniform([-20, 0], [80, 50], (40, 2))
    c = vs.cell_moments(p, d, phi, range=9.0)
    for k, cell in enumerate(vs.cells(p, d, 9.0)):
        m = vs.moments(cell, phi)
        assert c.mass[k] == pytest.approx(m.mass, rel=1e-12, abs=1e-300)
    observed = vs.metrics(p, d, phi, range=9.0).cells
    np.testing.assert_allclose(observed.mass, c.mass, rtol=1e-12, atol=1e-300)  # its limited cells cut from the unlimited ones
    two = vs.cell_moments(p, d, phi, range=9.0, threads=2)
    np.testing.assert_array_equal(two.centroid, c.centroid)  # the same bytes for any thread count


def test_density_evaluates_eq_2_9():
    g = vs.Gaussian.with_covariance((1.0, 2.0), np.array([[4.0, 1.0], [1.0, 2.0]]), 3.0)
    phi = vs.Density(uniform=0.5, gaussians=[g])
    q = np.array([[2.0, 1.0]])
    d = q[0] - np.array([1.0, 2.0])
    expected = 0.5 + 3.0 * math.exp(-0.5 * d @ np.linalg.inv(np.array([[4.0, 1.0], [1.0, 2.0]])) @ d)
    assert phi(q)[0] == pytest.approx(expected, rel=1e-14)


def test_bad_input_is_named():
    d = vs.Domain.square(10)
    with pytest.raises(ValueError, match=r"positions: expected an array of shape \(n, 2\)"):
        vs.cell_moments(np.zeros((3, 3)), d, vs.Density())
    with pytest.raises(ValueError):
        vs.Domain(np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]))  # collinear
    with pytest.raises(ValueError):
        vs.Gaussian((0, 0), -1.0)
