"""Scenarios, whole runs and a simulation stepped from Python."""
import numpy as np
import pytest

import voroswarm as vs

SMALL = """
name: small
duration: 10
domain: {square: 50}
sensing: {range: 15}
team: {count: 6, spawn: {center: [25, 25], radius: 8}}
controller: {max_speed: 2}
"""


def test_scenario_errors_name_the_source_line_and_key():
    with pytest.raises(vs.ScenarioError, match=r"mine\.yaml:3.*sensing\.range"):
        vs.parse_scenario("duration: 5\ndomain: {square: 50}\nsensing: {range: -1}\n", "mine.yaml")
    with pytest.raises(vs.ScenarioError, match="team.count"):
        vs.parse_scenario(SMALL, overrides=["team.count=many"])


def test_overrides_and_the_resolved_yaml():
    s = vs.parse_scenario(SMALL, "small.yaml")
    t = s.with_overrides(["team.count=9", "seed=4"])
    assert (s.team_size, t.team_size, t.seed) == (6, 9, 4)
    assert vs.parse_scenario(t.to_yaml()).to_yaml() == t.to_yaml()
    assert s.domain.area == pytest.approx(2500.0)


def test_run_returns_the_time_series():
    s = vs.parse_scenario(SMALL)
    r = vs.run(s)
    m = r["metrics"]
    assert len(m["t"]) == 101  # 10 Hz over 10 s, and the end
    assert m["t"][-1] == pytest.approx(10.0)
    assert r["final_positions"].shape == (6, 2)
    assert len(r["tracks"]) == 6 and r["tracks"][0].shape[1] == 2
    assert m["cvt_error"][-1] < m["cvt_error"][0]
    np.testing.assert_array_equal(vs.run(s, threads=2)["final_positions"], r["final_positions"])


def test_stepping_from_python_is_the_same_run():
    s = vs.parse_scenario(SMALL)
    sim = vs.Simulation(s)
    while not sim.finished:
        sim.step_control()
    np.testing.assert_array_equal(sim.positions, vs.run(s)["final_positions"])


def test_a_controller_written_in_python_flies_the_team():
    s = vs.parse_scenario(SMALL)
    # Holding still: every agent's command replaced by zero after each of its ticks.
    sim = vs.Simulation(s)
    start = sim.positions.copy()
    while not sim.finished:
        sim.step_control()
        sim.set_velocities(np.zeros((sim.size, 2)))
    np.testing.assert_allclose(sim.positions, start, atol=1e-12)
    # Replaying the agents' own commands changes nothing.
    sim = vs.Simulation(s)
    while not sim.finished:
        sim.step_control()
        sim.set_velocities(sim.set_points())
    np.testing.assert_array_equal(sim.positions, vs.run(s)["final_positions"])
    # Our own law: half the agents' gain towards the same centroids; the team still converges.
    sim = vs.Simulation(s)
    first = sim.metrics()["cvt_error"]
    while not sim.finished:
        sim.step_control()
        sim.set_velocities(0.5 * (sim.targets() - sim.positions))
    assert sim.metrics()["cvt_error"] < first
    with pytest.raises(ValueError, match=r"velocities: expected an array of shape \(6, 2\)"):
        sim.set_velocities(np.zeros((5, 2)))


def test_perception_estimates_are_visible(source_dir):
    s = vs.load_scenario(str(source_dir / "examples/perception/moving_vehicle.yaml"), ["duration=5"])
    sim = vs.Simulation(s)
    while not sim.finished:
        sim.step_control()
    e = sim.estimates()
    assert e.shape == (6, 2) and np.isfinite(e).all()


def test_a_run_with_perception_returns_the_estimates(source_dir):
    r = vs.run(vs.load_scenario(str(source_dir / "examples/perception/moving_vehicle.yaml"), ["duration=65"]))
    p = r["perception"]
    k, n = len(p["t"]), 6
    assert p["estimates"].shape == (k, n, 3) and p["target"].shape == (k, 2)
    late = p["t"] >= 60
    error = np.hypot(*(p["estimates"][late, :, :2] - p["target"][late, None, :]).transpose(2, 0, 1))
    errors = np.sort(error[np.isfinite(error)])
    nearest_rank = errors[int(np.ceil(0.5 * len(errors))) - 1]  # the summary's median, recomputed (float32 samples)
    assert nearest_rank == pytest.approx(p["median_error"], rel=1e-5)
    from voroswarm import plot
    import matplotlib

    matplotlib.use("Agg")
    assert len(plot.estimates(p)[0].lines) == n + 1


def test_each_agents_own_cell_is_its_cell_in_the_team():
    # A perfect radio at the control rate: at a tick every agent heard every other's position of
    # that tick, so the cell it built is its cell among the true positions (computed here by the
    # observer's path, geometry's team cells).
    s = vs.parse_scenario(SMALL)
    sim = vs.Simulation(s)
    for _ in range(5):
        sim.step_control()
    own = sim.cells()
    team = vs.cells(sim.positions, s.domain, s.range)
    for a, b in zip(own, team):
        np.testing.assert_allclose(a.outline(0.01), b.outline(0.01), atol=1e-9)
