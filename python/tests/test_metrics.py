"""The observer's metrics against closed forms."""
import math

import numpy as np
import pytest

import voroswarm as vs


def test_one_agent_at_the_centre_of_a_uniform_square():
    a = 10.0
    m = vs.metrics(np.array([[a / 2, a / 2]]), vs.Domain.square(a), vs.Density(uniform=1.0))
    assert m.H == pytest.approx(-(a**4) / 6.0, rel=1e-13)  # −∫∫ (x² + y²) over [−a/2, a/2]²
    assert m.A == pytest.approx(1.0, rel=1e-14)
    assert m.E is None
    assert m.cvt_error == pytest.approx(0.0, abs=1e-12)


def test_limited_range_covers_disks():
    a, r = 100.0, 5.0
    p = np.array([[20.0, 20.0], [70.0, 60.0]])
    m = vs.metrics(p, vs.Domain.square(a), vs.Density(uniform=1.0), range=r)
    assert m.A == pytest.approx(2 * math.pi * r * r / (a * a), rel=1e-13)
    assert m.E == pytest.approx(1.0, rel=1e-13)


def test_lloyd_steps_lower_the_cvt_error():
    rng = np.random.default_rng(11)
    d = vs.Domain.square(50)
    phi = vs.Density(uniform=0.0, gaussians=[vs.Gaussian((20, 30), 8.0)])
    p = rng.uniform(0, 50, (16, 2))
    errors = []
    for _ in range(30):
        errors.append(vs.metrics(p, d, phi).cvt_error)
        p = vs.lloyd_step(p, d, phi)
    assert errors[-1] < 0.1 * errors[0]
    H = [vs.metrics(q, d, phi).H for q in [p, vs.lloyd_step(p, d, phi)]]
    assert H[1] >= H[0] - 1e-9 * abs(H[0])  # Lloyd never lowers H
