domain: {polygon: [[0, 0], [4, 0], [2, 3]]}
density: {gaussians: [{mean: [1, 1], covariance: [[1, 0.9], [0.9, 1]], weight: 2}]}
team: {positions: [[1, 1], [2, 1]]}
