"""The sphere and the triangulation from Python, against closed forms."""
import math

import numpy as np
import pytest

import voroswarm as vs


def icosahedron():
    g = (1 + math.sqrt(5)) / 2
    v = [(0, s1, s2 * g) for s1 in (-1, 1) for s2 in (-1, 1)]
    v += [(s1, s2 * g, 0) for s1 in (-1, 1) for s2 in (-1, 1)]
    v += [(s2 * g, 0, s1) for s1 in (-1, 1) for s2 in (-1, 1)]
    v = np.array(v, dtype=float)
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def test_the_icosahedron_is_a_fixed_point_of_lloyd_on_the_sphere():
    sites = icosahedron()
    moved = vs.sphere_lloyd_step(sites)
    assert np.abs(moved - sites).max() <= 1e-12
    c = vs.sphere_coverage(sites)
    assert c["mass"].sum() == pytest.approx(4 * math.pi, rel=1e-12)  # the whole unit sphere, uniform density
    np.testing.assert_allclose(c["mass"], 4 * math.pi / 12, rtol=1e-12)
    assert c["cvt_error"] <= 1e-12


def test_lloyd_on_the_hemisphere_never_raises_the_cost():
    rng = np.random.default_rng(5)
    p = rng.normal(size=(9, 3))
    p[:, 2] = np.abs(p[:, 2]) + 0.1
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    phi = vs.SphericalDensity(uniform=0.2, gaussians=[vs.GeodesicGaussian((0.3, 0.2, 1.0), 0.4)])
    H = []
    for _ in range(15):
        H.append(vs.sphere_coverage(p, phi, hemisphere=(0, 0, 1))["H"])
        p = vs.sphere_lloyd_step(p, phi, hemisphere=(0, 0, 1))
    assert all(b >= a - 1e-12 * abs(a) for a, b in zip(H, H[1:]))


def test_above_a_minimum_elevation_the_whole_cap_and_its_closed_form():
    # One site on a hemisphere tilted about x, above 0.4 rad: its part is the cap, of area
    # 2π (1 − sin e) (its mass under a uniform density); the site at the cap's centre is centroidal.
    pole = np.array([0.0, -math.sin(0.3), math.cos(0.3)])
    c = vs.sphere_coverage(pole[None, :], hemisphere=tuple(pole), min_elevation=0.4)
    assert c["mass"][0] == pytest.approx(2 * math.pi * (1 - math.sin(0.4)), rel=1e-13)
    assert c["cvt_error"] <= 1e-13
    with pytest.raises(ValueError, match="give its pole"):
        vs.sphere_coverage(pole[None, :], min_elevation=0.4)


def test_triangulation_of_exact_bearings_is_the_target():
    target = np.array([12.0, -7.0, 0.5])
    sensors = np.array([[40.0, 10.0, 15.0], [-20.0, 30.0, 14.0], [0.0, -40.0, 16.0], [50.0, -30.0, 15.0]])
    d = target - sensors
    bearings = np.stack([np.arctan2(d[:, 1], d[:, 0]), np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1]))], axis=1)
    t = vs.triangulate(sensors, bearings)
    assert t["status"] == "ok" and t["inliers"] == 4
    np.testing.assert_allclose(t["x"], target, atol=1e-9)
    assert np.all(np.linalg.eigvalsh(t["covariance"]) > 0)
    assert vs.triangulate(sensors[:1], bearings[:1])["status"] == "too_few_views"
    with pytest.raises(ValueError, match="bearings: expected an array of shape"):
        vs.triangulate(sensors, bearings[:2])
