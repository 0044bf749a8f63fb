name: hemisphere, 6 drones, uniform
description: >
  Thesis 5.3.2: take-off, planar dispersion over the field, coverage of the hemisphere of
  R = 15 m around an object at the field's centre, back to planar coverage, landing. The speed
  is capped at 8 m/s as in the field trials; each drone faces the object on the hemisphere.
  Set team.count to 9 or 12 for the thesis' other team sizes.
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
