# A large team as users bring one: 10 000 drones on a 1 km square over two Gaussians, r = 15 m,
# radio range 30 m at 10 Hz, Lloyd capped at 5 m/s, no noise, 10 s. The whole-process benchmark of
# docs/benchmarks.md:
#   /usr/bin/time -v voroswarm run examples/large_team_10k.yaml --out large_team
name: 10 000 drones
duration: 10
domain: {square: 1000}
density:
  gaussians:
    - {mean: [300, 400], sigma: 150, weight: 1}
    - {mean: [700, 650], sigma: 100, weight: 0.7}
sensing: {range: 15}
team: {count: 10000, spawn: {center: [500, 500], radius: 450, min_separation: 2}}
controller: {law: lloyd, gain: 1.0, max_speed: 5, rate: 10}
radio: {range: 30, rate: 10}
