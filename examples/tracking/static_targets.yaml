# Thesis 4.1.4-4.1.5, "multiple static targets" (fig. 4.4): three points of interest of
# different weight on a 200 x 200 m area, r = 200 m, the smooth law of eq. (4.2), 8 m/s cap.
#   voroswarm run examples/tracking/static_targets.yaml --out static_targets
name: multiple static targets
duration: 120
domain: {square: 200}
density:
  uniform: 0.01
  targets:
    - {at: [50, 60], sigma: 18, weight: 1}
    - {at: [150, 50], sigma: 14, weight: 0.7}
    - {at: [110, 160], sigma: 22, weight: 0.9}
sensing: {range: 200}
team: {count: 12, spawn: {center: [100, 100], radius: 30, min_separation: 2}}
controller: {law: smooth, gain: 1, smoothness: 1, max_speed: 8, rate: 10}
radio: {range: 200, rate: 10, timeout: 1}
uplink: {rate: 1}
noise: {position: 1}
