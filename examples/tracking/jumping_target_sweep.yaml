# Thesis 4.1.5: a single jumping target (thesis fig. 4.5) with 6, 12 and 24 drones, under the
# proportional law (2.8) and the smooth law (4.2), five seeds each (30 runs).
#   voroswarm sweep examples/tracking/jumping_target_sweep.yaml --out jumping_target_sweep
scenario: jumping_target.yaml
seeds: 5
grid:
  controller.law: [lloyd, smooth]
  team.count: [6, 12, 24]
plot:
  lines: team.count
  panels: [controller.law]
  metrics: [H, A, E]
