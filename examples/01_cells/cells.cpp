// 01: the cells of a team and their moments. Twenty agents in a 100 m square over a Gaussian
// density; every agent's limited cell (range 25 m), its mass and centroid. python: cells.py.
#include <cstdio>
#include <random>
#include <vector>

#include "voroswarm/coverage/metrics.hpp"

int main() {
  using namespace voroswarm;
  const geometry::ConvexPolygon domain = geometry::ConvexPolygon::rectangle(0, 0, 100, 100);
  const density::Density phi{0.01, {density::Gaussian::isotropic(Vec2(30, 60), 15.0, 1.0)}};
  std::vector<Vec2> p;
  for (int i = 0; i < 20; ++i) p.emplace_back(5.0 + 4.5 * i, 50.0 + 40.0 * ((i * 7) % 10 - 4.5) / 4.5);  // a fixed zigzag
  std::vector<coverage::AgentCellSummary> cells(p.size());
  geometry::TeamCellsWorkspace workspace;
  coverage::summarize_team_cells(domain, phi, p, 25.0, workspace, cells);
  double mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::printf("agent %2zu at (%6.2f, %6.2f): area %9.3f m², mass %9.5f, centroid (%7.3f, %7.3f)\n", i, p[i].x(), p[i].y(),
                cells[i].area_m2, cells[i].mass, cells[i].centroid_W.x(), cells[i].centroid_W.y());
    mass += cells[i].mass;
  }
  std::printf("total mass %.6f\n", mass);
}
