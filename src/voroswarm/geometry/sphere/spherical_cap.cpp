#include "voroswarm/geometry/sphere/spherical_cap.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace voroswarm::geometry::sphere {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The angle from u to w about the pole, counter-clockwise seen from outside, in [0, 2π).
double azimuth_between(const Vec3& pole, const Vec3& u, const Vec3& w) {
  const Vec3 a = u - pole.dot(u) * pole, b = w - pole.dot(w) * pole;
  const double phi = std::atan2(pole.dot(a.cross(b)), a.dot(b));
  return phi < 0.0 ? phi + kTwoPi : phi;
}

// Where the great-circle arc from a to b (the shorter) crosses the cap's circle, in order along
// it: f(θ) = x(θ) · pole − h = r cos(θ − θ₀) − h along x(θ) = cos θ a + sin θ t̂.
int crossings(const Vec3& a, const Vec3& b, const SphericalCap& cap, Vec3 (&out)[2]) {
  const Vec3 towards = b - a.dot(b) * a;
  if (!(towards.norm() > 0.0)) return 0;
  const Vec3 t = towards.normalized();
  const double span = geodesic_distance(a, b);
  const double p = cap.pole.dot(a), q = cap.pole.dot(t), r = std::hypot(p, q);
  if (!(r > cap.height)) return 0;
  const double centre = std::atan2(q, p), half = std::acos(cap.height / r);
  int n = 0;
  for (const double theta : {centre - half, centre + half}) {
    double th = theta;
    while (th < 0.0) th += kTwoPi;
    while (th >= kTwoPi) th -= kTwoPi;
    if (th > 0.0 && th < span) out[n++] = (std::cos(th) * a + std::sin(th) * t).normalized();
  }
  if (n == 2 && (out[0] - a).squaredNorm() > (out[1] - a).squaredNorm()) std::swap(out[0], out[1]);
  return n;
}

bool contains(const SphericalPolygon& polygon, const Vec3& x) {
  const std::vector<Vec3>& v = polygon.vertices;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (x.dot(v[k].cross(v[(k + 1) % v.size()])) < 0.0) return false;
  return true;
}

}  // namespace

void clip_to_cap(const SphericalPolygon& polygon, const SphericalCap& cap, CappedPolygon& out) {
  if (!(cap.height >= 0.0 && cap.height < 1.0)) throw std::invalid_argument("cap height: expected a number in [0, 1)");
  out.cap = cap;
  out.corners.clear();
  out.along_cap.clear();
  out.whole_cap = false;
  const std::vector<Vec3>& v = polygon.vertices;
  bool crossed = false;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec3 &a = v[k], &b = v[(k + 1) % v.size()];
    const bool a_in = a.dot(cap.pole) >= cap.height, b_in = b.dot(cap.pole) >= cap.height;
    if (a_in) out.corners.push_back(a), out.along_cap.push_back(0);
    Vec3 x[2];
    const int n = crossings(a, b, cap, x);
    // In, out: one crossing, where the boundary leaves along the circle; out, in: one, where it
    // comes back; out, out: none or a dip through the cap (leaving at the second).
    if (a_in && !b_in && n >= 1) out.corners.push_back(x[n - 1]), out.along_cap.push_back(1), crossed = true;
    if (a_in && !b_in && n == 0) out.along_cap.back() = 1, crossed = true;  // a on the circle: it leaves there
    if (!a_in && b_in && n >= 1) out.corners.push_back(x[0]), out.along_cap.push_back(0), crossed = true;
    if (!a_in && !b_in && n == 2) {
      out.corners.push_back(x[0]), out.along_cap.push_back(0);
      out.corners.push_back(x[1]), out.along_cap.push_back(1), crossed = true;
    }
  }
  if (!crossed && out.corners.size() < v.size()) {  // wholly outside the cap, or the cap within it
    out.corners.clear(), out.along_cap.clear();
    out.whole_cap = v.size() >= 3 && contains(polygon, cap.pole);
  }
}

double CappedPolygon::area() const {
  const double h = cap.height;
  if (whole_cap) return kTwoPi * (1.0 - h);
  if (empty()) return 0.0;
  // The fan from the chord polygon's area centroid, which a convex polygon contains (its corners'
  // mean may vanish: four points on a great circle); two corners have no chord polygon, and
  // their triangles from any apex cancel.
  const Vec3 chords = polygon_first_moment(corners);
  const Vec3 inside = chords.norm() > 0.0 ? Vec3(chords.normalized()) : cap.pole;
  double a = 0.0;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Vec3 &u = corners[k], &w = corners[(k + 1) % corners.size()];
    a += triangle_area(inside, u, w);
    if (along_cap[k]) a += azimuth_between(cap.pole, u, w) * (1.0 - h) - triangle_area(cap.pole, u, w);  // sector less triangle
  }
  return a;
}

Vec3 CappedPolygon::first_moment() const {
  const double h = cap.height, s = std::sqrt(1.0 - h * h);
  const Vec3& c = cap.pole;
  if (whole_cap) return std::numbers::pi * s * s * c;
  Vec3 m = Vec3::Zero();
  if (empty()) return m;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Vec3 &u = corners[k], &w = corners[(k + 1) % corners.size()];
    if (!along_cap[k]) {
      const Vec3 n = u.cross(w);
      if (n.norm() > 0.0) m += 0.5 * geodesic_distance(u, w) * n.normalized();
      continue;
    }
    const Vec3 e1 = (u - h * c).normalized(), e2 = c.cross(e1);
    const double phi = azimuth_between(c, u, w);
    m += 0.5 * s * (s * phi * c - h * (std::sin(phi) * e1 + (1.0 - std::cos(phi)) * e2));
  }
  return m;
}

Vec3 CappedPolygon::vertex_mean() const { return whole_cap ? cap.pole : polygon_vertex_mean(corners); }

void CappedPolygon::sampled(double max_step_rad, SphericalPolygon& out) const {
  out.vertices.clear();
  const double h = cap.height, s = std::sqrt(1.0 - h * h);
  const Vec3& c = cap.pole;
  auto arc = [&](const Vec3& from, double phi) {
    const Vec3 e1 = (from - h * c).normalized(), e2 = c.cross(e1);
    const int pieces = std::max(1, static_cast<int>(std::ceil(phi / max_step_rad)));
    for (int j = 0; j < pieces; ++j) {
      const double a = phi * j / pieces;
      out.vertices.push_back((h * c + s * (std::cos(a) * e1 + std::sin(a) * e2)).normalized());
    }
  };
  if (whole_cap) {
    arc((c.unitOrthogonal() * s + h * c).normalized(), kTwoPi);
    return;
  }
  for (std::size_t k = 0; k < corners.size(); ++k) {
    if (along_cap[k]) arc(corners[k], azimuth_between(c, corners[k], corners[(k + 1) % corners.size()]));
    else out.vertices.push_back(corners[k]);
  }
}

}  // namespace voroswarm::geometry::sphere
