# Thesis 4.1.4-4.1.5, "single target that varies discretely and non-continuously" (fig. 4.5):
# one target that jumps between three mirror-image places at 40 s and 80 s (the optimal H is the
# same at each); summary.json reports how long H took to come back within 5 % of its value
# before each jump.
#   voroswarm run examples/tracking/jumping_target.yaml --out jumping_target
name: single jumping target
duration: 120
domain: {square: 200}
density:
  uniform: 0.01
  targets:
    - {at: [60, 60], jumps: [{t: 40, to: [140, 140]}, {t: 80, to: [60, 140]}], sigma: 20, weight: 1}
sensing: {range: 200}
team: {count: 12, spawn: {center: [100, 100], radius: 30, min_separation: 2}}
controller: {law: smooth, gain: 1, smoothness: 1, max_speed: 8, rate: 10}
radio: {range: 200, rate: 10, timeout: 1}
uplink: {rate: 1}
noise: {position: 1}
