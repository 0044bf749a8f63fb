#include "voroswarm/geometry/sphere/spherical_cell.hpp"

#include <numbers>

namespace voroswarm::geometry::sphere {

double SphericalCell::area() const { return whole_sphere ? 4.0 * std::numbers::pi : polygon.area_around(site); }

void voronoi_cell(const Vec3& site, std::span<const Vec3> neighbours, const SphericalPolygon* domain, SphericalCell& cell,
                  std::vector<Vec3>& scratch) {
  cell.site = site;
  cell.whole_sphere = false;
  cell.polygon.vertices.clear();
  std::size_t first = 0;
  if (domain) {
    cell.polygon = *domain;
  } else {
    // The cell lies in the hemisphere of the first bisector: start there.
    while (first < neighbours.size() && (site - neighbours[first]).norm() < kCoincidentChord) ++first;
    if (first == neighbours.size()) {
      cell.whole_sphere = true;
      return;
    }
    cell.polygon = SphericalPolygon::hemisphere(site - neighbours[first]);
    ++first;
  }
  for (std::size_t j = first; j < neighbours.size() && !cell.polygon.empty(); ++j) {
    const Vec3 normal = site - neighbours[j];
    if (normal.norm() < kCoincidentChord) continue;
    clip(cell.polygon, normal, scratch);
  }
  drop_straight_vertices(cell.polygon);
}

}  // namespace voroswarm::geometry::sphere
