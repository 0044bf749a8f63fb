# Thesis 4.1.4, fig. 4.8-4.10: the field sequence with vision in the loop. Two points the operator
# marks shape the density for the first 60 s; a vehicle drives across the area at 2 m/s the whole
# time, and from 60 s on the drones cover the density of their own estimate of it: each drone's
# forward camera detects it, the sightings travel in the beacons, and every drone triangulates
# them. The operator never knows where the vehicle is.
#   voroswarm run examples/perception/moving_vehicle.yaml --out moving_vehicle
name: moving vehicle, vision in the loop
duration: 150
domain: {square: 200}
density:
  uniform: 0.01
  targets:
    - {at: [60, 70], sigma: 18, weight: 1, disappear: 60}
    - {at: [140, 130], sigma: 18, weight: 1, disappear: 60}
    # The vehicle: in the truth's density (the observer's) from 60 s, seen by the cameras always.
    - {waypoints: [[30, 40], [170, 60], [150, 170], [40, 150]], speed: 2, sigma: 15, weight: [[60, 0], [60.01, 1]], detectable: true}
sensing: {range: 200}
team: {count: 6, spawn: {center: [100, 100], radius: 30, min_separation: 2}}
controller: {law: smooth, gain: 1, smoothness: 1, max_speed: 8, rate: 10}
radio: {range: 200, rate: 10, timeout: 1}
uplink: {rate: 1, latency: 0.2}
noise: {position: 1}
vehicle: {altitude: 15}
perception:
  enabled: true
  from: 60
  camera: {fov: 1.5708, width: 1280, height: 720, tilt: 0.35}
  # The region of interest around the vehicle: 15 m for a sure estimate, wider for an unsure one.
  density: {sigma_min: 15, sigma_max: 60}
