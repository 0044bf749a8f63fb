# Thesis 5.3.3.1, fig. 5.12-5.13: H and E_CVT on the hemisphere of R = 15 m for teams of 6, 9
# and 12 quadrotors, mean ± std over ten seeded spawns (30 runs, about 10 s on two cores).
#   voroswarm sweep examples/hemisphere/team_sizes.yaml --out hemisphere_sweep
scenario: uniform.yaml
seeds: 10
grid:
  team.count: [6, 9, 12]
plot:
  lines: team.count
  panels: []
  metrics: [sphere_H, sphere_cvt_error]
