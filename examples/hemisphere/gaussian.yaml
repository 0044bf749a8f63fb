name: hemisphere, 6 drones, Gaussian-biased
description: >
  Thesis 5.3.3, fig. 5.14 (d)-(f): the mission of uniform.yaml under a geodesic Gaussian (eq. 5.8)
  about the direction 60° above the horizon towards the east, σ = 20°, on no uniform part: the
  drones gather on the side of the object it favours. Vary team.count and
  hemisphere.density.gaussians for the thesis' other panels.
seed: 1
duration: 180
domain: {square: 60}
team: {count: 6, spawn: {center: [30, 30], radius: 8, min_separation: 2}}
controller: {gain: 0.5, max_speed: 8}
vehicle: {model: quadrotor, altitude: 8, climb_rate: 2}
hemisphere:
  start: 30
  end: 150
  center: [30, 30, 0]
  radius: 15
  density:
    gaussians: [{elevation: 1.0472, azimuth: 0, sigma: 0.3491}]
