# Thesis 3.2.2 (field test, fig. 3.6): seven drones over a 50 x 50 m field in the desert, uniform
# density, sensing range r = 50 m, speed capped at 2 m/s, GPS noise of about 1 m, a single-hop
# radio that reaches the whole field. The drones start bunched near the centre after take-off.
name: field test 3.2.2
seed: 1
duration: 120
time_step: 0.01
domain:
  square: 50
sensing:
  range: 50
team:
  count: 7
  spawn: {center: [25, 25], radius: 5, min_separation: 0.5}
controller: {law: lloyd, gain: 1.0, max_speed: 2.0, rate: 10}
radio: {range: .inf, rate: 10, latency: 0.05, loss: 0.0, timeout: 1.0}
noise: {position: 1.0}
