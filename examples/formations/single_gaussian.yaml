# Thesis 4.2.6.2, fig. 4.16d: three clusters of three drawn to one Gaussian. The virtual agents
# share it by Lloyd and the nine drones close up around it in what looks like one cluster, each
# kept D_s = 2 m from every other drone by the safety filter.
#   voroswarm run examples/formations/single_gaussian.yaml --out single_gaussian
name: three clusters, one Gaussian
duration: 120
domain: {square: 50}
density: {gaussians: [{mean: [25, 25], sigma: 4}]}
sensing: {range: 10}
team:
  positions: [[8, 8], [12, 8], [10, 11.5],  [38, 8], [42, 8], [40, 11.5],  [23, 40], [27, 40], [25, 43.5]]
controller: {gain: 1, max_speed: 1, rate: 10}
radio: {range: 10, rate: 10, latency: 0.05, timeout: 1}
noise: {position: 0.05}
safety: {enabled: true, min_separation: 2, gamma: 5}
clusters: {size: 3, kappa: 0.1, slack_weight: 1}
