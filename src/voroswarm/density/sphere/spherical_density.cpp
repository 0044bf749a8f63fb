#include "voroswarm/density/sphere/spherical_density.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::density::sphere {
namespace {

using geometry::sphere::triangle_area;

// Σ φ_G(q_Δ) A_Δ and Σ φ_G(q_Δ) A_Δ q_Δ over the 4^level triangles of abc (eqs. 5.10–5.11).
void add_gaussians(const SphericalDensity& phi, const Vec3& a, const Vec3& b, const Vec3& c, int level, SphericalMoments& out) {
  if (level > 0) {
    const Vec3 ab = (a + b).normalized(), bc = (b + c).normalized(), ca = (c + a).normalized();
    add_gaussians(phi, a, ab, ca, level - 1, out);
    add_gaussians(phi, ab, b, bc, level - 1, out);
    add_gaussians(phi, ca, bc, c, level - 1, out);
    add_gaussians(phi, ab, bc, ca, level - 1, out);
    return;
  }
  const Vec3 centre = (a + b + c).normalized();
  double value = 0.0;
  for (const GeodesicGaussian& g : phi.gaussians) value += g.at(centre);
  const double w = value * triangle_area(a, b, c);
  out.mass += w;
  out.first += w * centre;
}

// The Gaussians' part over the fan of `polygon`'s triangles from `centre` (eq. 5.9).
void add_fan_gaussians(const SphericalDensity& phi, const geometry::sphere::SphericalPolygon& polygon, const Vec3& centre, int subdivisions,
                       SphericalMoments& out) {
  const std::vector<Vec3>& v = polygon.vertices;
  for (std::size_t k = 0; k < v.size(); ++k) add_gaussians(phi, centre, v[k], v[k + 1 == v.size() ? 0 : k + 1], subdivisions, out);
}

}  // namespace

double GeodesicGaussian::at(const Vec3& q) const {
  const double d = geometry::sphere::geodesic_distance(q, mean);
  return weight * std::exp(-0.5 * d * d / (sigma_rad * sigma_rad));
}

double SphericalDensity::at(const Vec3& q) const {
  double value = uniform_weight;
  for (const GeodesicGaussian& g : gaussians) value += g.at(q);
  return value;
}

void SphericalDensity::validate() const {
  auto non_negative = [](double v, const std::string& field) {
    if (!(v >= 0.0 && std::isfinite(v))) throw std::invalid_argument(field + ": expected a finite number >= 0, got " + format_number(v));
  };
  non_negative(uniform_weight, "uniform");
  for (std::size_t k = 0; k < gaussians.size(); ++k) {
    const GeodesicGaussian& g = gaussians[k];
    const std::string at = "gaussians[" + std::to_string(k) + "]";
    if (!(std::abs(g.mean.norm() - 1.0) < 1e-9)) throw std::invalid_argument(at + ".mean: expected a unit direction");
    if (!(std::isfinite(g.sigma_rad) && g.sigma_rad > 0.0))
      throw std::invalid_argument(at + ".sigma: expected a finite number > 0, got " + format_number(g.sigma_rad));
    non_negative(g.weight, at + ".weight");
  }
}

SphericalMoments cell_moments(const geometry::sphere::SphericalPolygon& cell, const Vec3& inside, const SphericalDensity& phi,
                              int subdivisions) {
  SphericalMoments out;
  if (cell.empty()) return out;
  const Vec3 centre = cell.fan_centre(inside);  // the fan's apex: `inside`, unless a vertex is near its antipode
  if (phi.uniform_weight != 0.0) {
    out.mass = phi.uniform_weight * cell.area_around(centre);
    out.first = phi.uniform_weight * cell.first_moment();
  }
  if (!phi.gaussians.empty()) add_fan_gaussians(phi, cell, centre, subdivisions, out);
  return out;
}

SphericalMoments capped_moments(const geometry::sphere::CappedPolygon& part, const SphericalDensity& phi, int subdivisions,
                                double max_step_rad) {
  SphericalMoments out;
  if (part.empty()) return out;
  if (phi.uniform_weight != 0.0) {
    out.mass = phi.uniform_weight * part.area();
    out.first = phi.uniform_weight * part.first_moment();
  }
  if (phi.gaussians.empty()) return out;
  thread_local geometry::sphere::SphericalPolygon boundary;  // reused: a drone's tick allocates only while it grows
  part.sampled(max_step_rad, boundary);
  add_fan_gaussians(phi, boundary, boundary.fan_centre(boundary.first_moment().normalized()), subdivisions, out);
  return out;
}

}  // namespace voroswarm::density::sphere
