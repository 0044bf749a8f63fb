# Thesis 4.2.6.2, fig. 4.16c: four clusters of three on a density of four Gaussians, one per
# cluster. The virtual agents spread by Lloyd on their cells of radius R_s/2 = 5 m among each
# other (eqs. 4.23-4.25) and each ends on one Gaussian, its drones in the 120° formation around
# it; no two drones of the team within D_s = 2 m, no mates farther apart than R_c = 10 m.
#   voroswarm run examples/formations/four_gaussians.yaml --out four_gaussians
name: four clusters, four Gaussians
duration: 120
domain: {square: 50}
density:
  gaussians:
    - {mean: [13, 13], sigma: 5}
    - {mean: [37, 13], sigma: 5}
    - {mean: [13, 37], sigma: 5}
    - {mean: [37, 37], sigma: 5}
sensing: {range: 10}
team:
  positions: [[19, 19], [23, 19], [21, 22.5],  [27, 19], [31, 19], [29, 22.5],
              [19, 27], [23, 27], [21, 30.5],  [27, 27], [31, 27], [29, 30.5]]
controller: {gain: 1, max_speed: 1, rate: 10}
radio: {range: 10, rate: 10, latency: 0.05, timeout: 1}
noise: {position: 0.05}
safety: {enabled: true, min_separation: 2, gamma: 5}
clusters: {size: 3, kappa: 0.1, slack_weight: 1}
