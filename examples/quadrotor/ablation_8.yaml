# Thesis 3.4.1: the 8-drone runs of the ablation at large Q and r, flown by quadrotors instead of
# single integrators. The ablation's set-up (examples/ablation/base.yaml: uniform density, N(0, 1) m
# position noise, spawned near the centre, no speed cap) on the 200 m square with r = 500 m;
# physics at the quadrotor default of 500 Hz.
name: ablation 3.2.1, 8 quadrotors, a = 200 m, r = 500 m
duration: 120
domain:
  square: 200
sensing:
  range: 500
team:
  count: 8
  spawn: {radius: 5, min_separation: 0.5}
controller: {law: lloyd, gain: 1.0, rate: 10}
radio: {range: .inf, rate: 10}
noise: {position: 1.0}
vehicle:
  model: quadrotor
  altitude: 10
  heading: {mode: keep}
