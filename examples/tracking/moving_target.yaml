# Thesis 4.1.4-4.1.5, "single time-varying target" (fig. 4.3): one target circling the area at
# 1.5 m/s; the ground station sends its density once a second with 0.2 s of latency.
#   voroswarm run examples/tracking/moving_target.yaml --out moving_target
name: single moving target
duration: 120
domain: {square: 200}
density:
  uniform: 0.01
  targets:
    - {circle: {center: [100, 100], radius: 60}, speed: 1.5, sigma: 20, weight: 1}
sensing: {range: 200}
team: {count: 12, spawn: {center: [100, 100], radius: 30, min_separation: 2}}
controller: {law: smooth, gain: 1, smoothness: 1, max_speed: 8, rate: 10}
radio: {range: 200, rate: 10, timeout: 1}
uplink: {rate: 1, latency: 0.2}
noise: {position: 1}
