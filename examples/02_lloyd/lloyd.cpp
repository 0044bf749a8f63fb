// 02: Lloyd's algorithm (thesis eq. 2.8) with full knowledge: sixteen agents over two Gaussians
// move to their cells' centroids, forty synchronous steps; H and E_CVT every ten. python: lloyd.py.
#include <cstdio>
#include <vector>

#include "voroswarm/coverage/metrics.hpp"

int main() {
  using namespace voroswarm;
  const geometry::ConvexPolygon domain = geometry::ConvexPolygon::rectangle(0, 0, 60, 60);
  const density::Density phi{0.0, {density::Gaussian::isotropic(Vec2(20, 40), 8.0, 1.0), density::Gaussian::isotropic(Vec2(45, 15), 6.0, 0.5)}};
  std::vector<Vec2> p;
  for (int i = 0; i < 16; ++i) p.emplace_back(28.0 + (i % 4), 28.0 + (i / 4));  // a tight block in the middle
  coverage::CoverageObserver observer(domain, phi, geometry::kUnlimitedRange);
  for (int step = 0; step <= 40; ++step) {
    const coverage::CoverageMetrics& m = observer.evaluate(p);
    if (step % 10 == 0) std::printf("step %2d: H %.6e, cvt_error %.6f m\n", step, m.H, m.cvt_error_m);
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = m.agents[i].centroid_W;  // gain 1: onto the centroid
  }
}
