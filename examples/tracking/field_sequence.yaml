# Thesis fig. 4.8-4.9, the field sequence: two static points of interest, then a target that
# drives across the area; at 90 s one drone loses its radio and lands, and the others close the
# gap through their neighbour timeouts alone.
#   voroswarm run examples/tracking/field_sequence.yaml --out field_sequence
name: field sequence
duration: 150
domain: {square: 200}
density:
  uniform: 0.01
  targets:
    - {at: [60, 70], sigma: 18, weight: 1, disappear: 60}
    - {at: [140, 130], sigma: 18, weight: 1, disappear: 60}
    - {waypoints: [[30, 40], [170, 60], [150, 170], [40, 150]], speed: 2, sigma: 20, weight: 1, appear: 60}
events:
  - {t: 90, fail: 2, then: land}
sensing: {range: 200}
team: {count: 6, spawn: {center: [100, 100], radius: 30, min_separation: 2}}
controller: {law: smooth, gain: 1, smoothness: 1, max_speed: 8, rate: 10}
radio: {range: 200, rate: 10, timeout: 1}
uplink: {rate: 1, latency: 0.2}
noise: {position: 1}
