# Thesis 4.2.6.2, fig. 4.17: two clusters whose virtual agents run the same circle in opposite
# directions from opposite points, so that the formations meet head-on twice a lap. The safety
# filter bends both out of each other's way (the formation CLFs rise, the slack lets them), and
# both close up again once past (ν back near zero).
#   voroswarm run examples/formations/crossing.yaml --out crossing
name: two clusters crossing
duration: 140
domain: {square: 50}
density: {uniform: 1}
sensing: {range: 10}
team:
  positions: [[37, 23], [37, 27], [40.5, 25],  [13, 23], [13, 27], [9.5, 25]]
controller: {gain: 1, max_speed: 1.5, rate: 10}
radio: {range: 10, rate: 10, latency: 0.05, timeout: 1}
noise: {position: 0.05}
safety: {enabled: true, min_separation: 2, gamma: 5}
clusters:
  size: 3
  kappa: 0.1
  slack_weight: 1
  paths:
    - {circle: {center: [25, 25], radius: 12}, speed: 0.6}
    - {circle: {center: [25, 25], radius: 12}, speed: 0.6, phase: 3.141592653589793, clockwise: true}
