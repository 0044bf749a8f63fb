"""03: a controller written in Python flying a simulated team.

The built-in field test (thesis 3.2.2: seven drones, 50 m square, speed cap 2 m/s) is run twice:
once with the agents' own smooth-gain law, once with a plain proportional law written here on the
centroids the agents computed from what they heard, u = k (C_i − p̂_i) capped at 2 m/s. Both
reach a centroidal configuration; the metrics at the end are printed side by side.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/03_python_controller/controller.py
"""
import numpy as np

import voroswarm as vs

SCENARIO = """
name: field test, 60 s
duration: 60
domain: {square: 50}
sensing: {range: 50}
team: {count: 7, spawn: {center: [25, 25], radius: 5, min_separation: 0.5}}
controller: {max_speed: 2}
noise: {position: 1}
"""


def proportional(sim, gain=0.8, cap=2.0):
    u = gain * (sim.targets() - sim.positions)  # the true position stands in for the estimate here
    speed = np.linalg.norm(u, axis=1, keepdims=True)
    return np.where(speed > cap, u * cap / np.maximum(speed, 1e-12), u)


scenario = vs.parse_scenario(SCENARIO, "controller.py")
own = vs.Simulation(scenario)
ours = vs.Simulation(scenario)
while not ours.finished:
    own.step_control()
    ours.step_control()
    ours.set_velocities(proportional(ours))
for name, sim in [("the agents' own law", own), ("the Python law", ours)]:
    m = sim.metrics()
    print(f"{name:20s}: H {m['H']:.5e}, A {m['A']:.4f}, cvt_error {m['cvt_error']:.3f} m")
