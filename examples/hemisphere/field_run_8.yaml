name: hemisphere, 8 drones, field run
description: >
  Thesis 5.3.2.2 and fig. 5.16: eight quadrotors through take-off, planar dispersion,
  hemispherical coverage of R = 15 m around the object above 11.5° of elevation and, at 110 s,
  the reduced radius of 10 m, then planar disengagement and landing; speed capped at 8 m/s, with what a field adds:
  position fixes of 0.3 m, gusts, a radio that loses one beacon in ten and delivers after 50 ms.
seed: 1
duration: 200
domain: {square: 60}
team: {count: 8, spawn: {center: [30, 30], radius: 10, min_separation: 3}}
controller: {gain: 0.5, max_speed: 8}
radio: {rate: 10, latency: 0.05, loss: 0.1, timeout: 1}
noise: {position: 0.3}
vehicle: {model: quadrotor, altitude: 8, climb_rate: 2}
wind: {velocity: [1, 0, 0], gust_std: 0.5, gust_time_constant: 2}
hemisphere:
  start: 30
  end: 170
  center: [30, 30, 0]
  radius: 15
  radius_changes: [[110, 10]]
  min_elevation: 0.2          # 11.5°: no drone lower than 2-3 m above the object's base
