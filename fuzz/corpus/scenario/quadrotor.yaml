# The field test of thesis 3.2.2 flown by quadrotors instead of single integrators: an F450-class
# vehicle (1.5 kg) with the geometric SE(3) controller at 100 Hz and physics at 500 Hz. Take-off
# to 10 m, coverage, then landing; the 2 m/s cap is the vehicle's; a light wind with gusts.
name: quadrotor field test
seed: 1
duration: 120
domain:
  square: 50
sensing:
  range: 50
team:
  count: 7
  spawn: {center: [25, 25], radius: 5, min_separation: 0.5}
controller: {law: lloyd, gain: 1.0, rate: 10}
radio: {range: .inf, rate: 10, latency: 0.05}
noise: {position: 1.0}
vehicle:
  model: quadrotor
  altitude: 10
  climb_rate: 1.0
  max_speed: 2.0
  max_acceleration: 4.0
  drag: 0.3
  gains: {k_I: 1.0, integral_limit: 3.0}
  heading: {mode: face_centroid}
wind: {velocity: [1.5, 0.5, 0], gust_std: 0.5, gust_time_constant: 3}
