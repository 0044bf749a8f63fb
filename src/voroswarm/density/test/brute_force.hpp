#pragma once
// Independent reference for cell moments: nested adaptive quadrature (Boost's Gauss–Kronrod) of
// the density itself in polar coordinates about the cell centre. Shares nothing with the
// Green's-theorem code but the Cell it integrates.
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "voroswarm/density/moments.hpp"

namespace voroswarm::density::testing {

// Distance from the cell centre c to the boundary along direction angle θ. The cell is convex
// and contains c, so it is the intersection of the half-planes left of its straight pieces and,
// when it has arcs, the disk of radius r.
inline double boundary_distance(const geometry::Cell& cell, double theta) {
  const Vec2 e(std::cos(theta), std::sin(theta));
  double reach = cell.has_arcs() ? cell.radius_m : 1e300;
  for (std::size_t k = 0; k < cell.piece_count(); ++k) {
    if (cell.is_arc(k)) continue;
    const Vec2 a = cell.piece_start(k), d = (cell.piece_end(k) - a).normalized();
    const double depth = cross(d, cell.center_W - a);  // >= 0: c inside
    const double approach = -cross(d, e);             // > 0: the ray heads out through this line
    if (approach > 0.0) reach = std::min(reach, depth / approach);
  }
  return reach;
}

// One 31-point Gauss–Kronrod pass (Boost's node tables): value, |K − G| and ∫|f|.
template <class F>
void gk_pass(const F& f, double a, double b, double& value, double& error, double& l1) {
  static const auto& x = boost::math::quadrature::gauss_kronrod<double, 31>::abscissa();
  static const auto& wk = boost::math::quadrature::gauss_kronrod<double, 31>::weights();
  static const auto& wg = boost::math::quadrature::gauss<double, 15>::weights();
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const double f0 = f(c);
  double kronrod = wk[0] * f0, gauss = wg[0] * f0, sum_abs = wk[0] * std::abs(f0);
  for (std::size_t j = 1; j < x.size(); ++j) {
    const double lo = f(c - h * x[j]), hi = f(c + h * x[j]);
    kronrod += wk[j] * (lo + hi);
    sum_abs += wk[j] * (std::abs(lo) + std::abs(hi));
    if (j % 2 == 0) gauss += wg[j / 2] * (lo + hi);
  }
  value = h * kronrod;
  error = std::abs(h * (kronrod - gauss));
  l1 = std::abs(h) * sum_abs;
}

template <class F>
double refine_gk(const F& f, double a, double b, double value, double error, double abs_tol, int depth) {
  if (depth == 0 || error <= abs_tol) return value;
  const double m = 0.5 * (a + b);
  double v1, e1, l1, v2, e2, l2;
  gk_pass(f, a, m, v1, e1, l1);
  gk_pass(f, m, b, v2, e2, l2);
  return refine_gk(f, a, m, v1, e1, 0.5 * abs_tol, depth - 1) + refine_gk(f, m, b, v2, e2, 0.5 * abs_tol, depth - 1);
}

// Adaptive Gauss–Kronrod to an error of tol·∫|f| over the whole interval: near-zero results
// (first moments about a central point) and negligible tails terminate quickly.
template <class F>
double adaptive_gk(const F& f, double a, double b, double tol, int depth) {
  double value, error, l1;
  gk_pass(f, a, b, value, error, l1);
  return refine_gk(f, a, b, value, error, tol * l1, depth);
}

/// ∫_cell f(q) dq by brute force in polar coordinates about the cell centre: adaptive
/// Gauss–Kronrod over θ between vertex directions, and over ρ ∈ [0, R(θ)] inside.
inline double integrate_over(const geometry::Cell& cell, const std::function<double(const Vec2&)>& integrand) {
  std::vector<double> angles = {0.0, 2 * std::numbers::pi};
  for (const Vec2& v : cell.vertices_W) {
    double a = std::atan2(v.y() - cell.center_W.y(), v.x() - cell.center_W.x());
    angles.push_back(a < 0 ? a + 2 * std::numbers::pi : a);
  }
  std::sort(angles.begin(), angles.end());
  double total = 0.0;
  for (std::size_t k = 0; k + 1 < angles.size(); ++k) {
    if (angles[k + 1] - angles[k] <= 1e-15) continue;
    auto ray = [&](double theta) {
      const Vec2 e(std::cos(theta), std::sin(theta));
      auto along = [&](double rho) { return rho * integrand(cell.center_W + rho * e); };
      return adaptive_gk(along, 0.0, boundary_distance(cell, theta), 1e-12, 14);
    };
    total += adaptive_gk(ray, angles[k], angles[k + 1], 1e-12, 14);
  }
  return total;
}

inline CellMoments brute_force_moments(const geometry::Cell& cell, const std::function<double(const Vec2&)>& phi) {
  CellMoments m;
  m.origin_W = cell.center_W;
  const Vec2 o = cell.center_W;
  m.mass = integrate_over(cell, phi);
  m.first.x() = integrate_over(cell, [&](const Vec2& q) { return (q.x() - o.x()) * phi(q); });
  m.first.y() = integrate_over(cell, [&](const Vec2& q) { return (q.y() - o.y()) * phi(q); });
  m.second = integrate_over(cell, [&](const Vec2& q) { return (q - o).squaredNorm() * phi(q); });
  return m;
}

}  // namespace voroswarm::density::testing
