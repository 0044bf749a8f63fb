# The density example of `voroswarm eval`: two Gaussians (one isotropic, one with a full
# covariance) over a 50 x 50 m field, sensing range 10 m.
domain:
  polygon: [[0, 0], [50, 0], [50, 50], [0, 50]]
density:
  gaussians:
    - {mean: [35, 35], sigma: 5.0, weight: 1.0}
    - {mean: [10, 20], covariance: [[4, 1], [1, 9]], weight: 0.5}
sensing:
  range: 10.0
