# Thesis 4.2.6.1 (figs. 4.14-4.15): one cluster of three drones tracks its virtual agent to a
# Gaussian past two obstacles, in the 120° formation on a circle of R_s/2 = 5 m, never within
# D_s = 2 m of each other or of an obstacle, never farther apart than R_c = 10 m; γ = 5, κ = 0.1,
# slack weight 1 as in the thesis. The Gaussian is wider than the thesis' (σ = 8 m, not 1 m) so
# that the virtual agent's 5 m cell feels its slope from the start: with σ = 1 m it would see no
# density until within a few metres of the mean.
#   voroswarm run examples/formations/single_cluster.yaml --out single_cluster
name: single cluster among obstacles
duration: 90
domain: {square: 60}
density: {gaussians: [{mean: [46, 42], sigma: 8}]}
sensing: {range: 10}
team: {count: 3, spawn: {center: [10, 10], radius: 4, min_separation: 3}}
controller: {gain: 1, max_speed: 1, rate: 10}
radio: {range: 10, rate: 10, latency: 0.05, timeout: 1}
noise: {position: 0.05}
safety: {enabled: true, min_separation: 2, gamma: 5}
clusters: {size: 3, kappa: 0.1, slack_weight: 1}
obstacles:
  - {center: [24, 21], radius: 2}
  - {center: [35, 33], radius: 1.5}
