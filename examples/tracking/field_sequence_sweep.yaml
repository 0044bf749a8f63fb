# Thesis 4.1.5: the field sequence with a drone lost at 90 s (thesis fig. 4.8-4.9) with 6, 12 and 24 drones, under the
# proportional law (2.8) and the smooth law (4.2), five seeds each (30 runs).
#   voroswarm sweep examples/tracking/field_sequence_sweep.yaml --out field_sequence_sweep
scenario: field_sequence.yaml
seeds: 5
grid:
  controller.law: [lloyd, smooth]
  team.count: [6, 12, 24]
plot:
  lines: team.count
  panels: [controller.law]
  metrics: [H, A, E]
