// Exact moments of one Gaussian over a cell, by Green's theorem in whitened coordinates
// u = L⁻¹(q − μ), where φ = w·g(u), g = exp(−|u|²/2) and dq = det L du. Needed in u-space:
//   m0 = ∫g,  m1 = ∫u g,  m2 = ∫u uᵀ g.
// With A = ∮u_x g du_y, B = ∮u_y g du_x, C = ∮u_y g du_y (each a divergence-theorem identity):
//   m1 = (−∮g du_y, ∮g du_x),  m2 = [[m0 − A, −C], [−C, m0 + B]].
// Along a straight piece u = h n + s t (unit tangent t, outward normal n, offset h), so
// g = e^{−h²/2} e^{−s²/2} and every term above is an error function or an exponential.
// m0 is the flux of a radial field F with div F = g:
//   near form  F = (1 − e^{−ρ²/2}) u/ρ²  (smooth; per edge [atan x − 2π T(|h|, x)], x = s/|h|),
//   far form   F = −e^{−ρ²/2} u/ρ²       (singular at 0; per edge −2π sign(h) [T(|h|, x)]),
// with T Owen's T function. The far form is used when the Gaussian centre lies outside the cell and
// at least one unit of u (one Mahalanobis unit, whatever the covariance's shape) from its
// boundary: there it avoids summing O(1) angles that cancel to a tiny mass, so the relative
// accuracy holds far into the tails. There every term also carries e^{shift}, shift <= c²/2 for a
// clearance c, and the weight e^{−shift}: a heavy component keeps its mass where e^{−ρ²/2} alone
// would underflow. Arcs (ellipses in u-space) are integrated with adaptive Gauss–Kronrod on the
// same integrands.
// Owen's T calls erf without forwarding its policy; by default Boost would then promote that erf
// to long double, which costs a sixth of the step for no digits we keep. Double it is.
#define BOOST_MATH_PROMOTE_DOUBLE_POLICY false
#include <boost/math/special_functions/owens_t.hpp>
#include <boost/math/quadrature/gauss.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

#include "voroswarm/density/internal/gauss_kronrod.hpp"
#include "voroswarm/density/internal/gaussian_moments.hpp"
#include "voroswarm/density/moments.hpp"

namespace voroswarm::density {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;  // m0, m1x, m1y, A, B, C
using NoPromotion = boost::math::policies::policy<boost::math::policies::promote_double<false>>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kSqrtHalfPi = 1.2533141373155002512;  // √(π/2)
constexpr double kInvSqrt2 = 0.70710678118654752440;
constexpr double kFarBoundary = 1.0;  // [u] boundary clearance that selects the far form
constexpr double kLogNegligible = -760.0;  // log of a mass bound below which a moment rounds to 0
constexpr double kArcRelTol = 1e-13;

double owens_t(double h, double a) { return boost::math::owens_t(h, a, NoPromotion()); }

// ∫_{sa}^{sb} e^{−s²/2} ds (sa <= sb), with erfc on a one-sided tail interval so it keeps its digits.
double gauss_line(double sa, double sb) {
  if (sa >= 1.0) return kSqrtHalfPi * (std::erfc(sa * kInvSqrt2) - std::erfc(sb * kInvSqrt2));
  if (sb <= -1.0) return kSqrtHalfPi * (std::erfc(-sb * kInvSqrt2) - std::erfc(-sa * kInvSqrt2));
  return kSqrtHalfPi * (std::erf(sb * kInvSqrt2) - std::erf(sa * kInvSqrt2));
}

// e^{x²} erfc(x) for x >= 0.7: directly while erfc(x) is a normal number, then the asymptotic
// series 1/(x√π) Σ (−1)^k (2k − 1)!! / (2x²)^k, whose terms shrink by at least 1/40 each for x >= 25.
double erfcx(double x) {
  if (x < 25.0) return std::exp(x * x) * std::erfc(x);
  const double r = 0.5 / (x * x);
  double term = 1.0, sum = 1.0;
  for (int k = 1; k <= 10; ++k) sum += (term *= -(2 * k - 1) * r);
  return sum / (x * 1.7724538509055160273);  // √π
}

// e^{shift} ∫_{sa}^{sb} e^{−(h² + s²)/2} ds, without forming either factor alone: in the
// shifted far form e^{−h²/2} may underflow where the product with e^{shift} does not.
double shifted_gauss_line(double h, double sa, double sb, double shift) {
  const double lo = sa >= 1.0 ? sa : -sb, hi = sa >= 1.0 ? sb : -sa;
  if (lo < 1.0) return std::exp(shift - 0.5 * h * h) * gauss_line(sa, sb);  // shift <= (h² + 1)/2 here
  const double tail = erfcx(lo * kInvSqrt2) - std::exp(-0.5 * (hi - lo) * (hi + lo)) * erfcx(hi * kInvSqrt2);
  return kSqrtHalfPi * std::exp(shift - 0.5 * (h * h + lo * lo)) * tail;
}

// Gauss–Legendre nodes on [−1, 1] (non-negative half of each symmetric rule) and weights.
template <int N>
struct Legendre {
  static const auto& x() { return boost::math::quadrature::gauss<double, N>::abscissa(); }
  static const auto& w() { return boost::math::quadrature::gauss<double, N>::weights(); }
};

// ∫_0^{τ_end} e^{−τ} / ((h² + s²) s) dτ with s = √(lo² + 2τ), lo > 2: the far-form edge integral
// after factoring out e^{−(h² + lo²)/2}. Smooth (nearest singularity at τ <= −2), so fixed
// Gauss–Legendre panels graded along the exponential give full precision; e^{−40} ends it. The
// panels are fixed, so e^{−τ} at the nodes of every whole panel is tabled once: only the panel
// that τ_end cuts evaluates exponentials.
constexpr double kTailPanels[] = {0.0, 0.5, 1.5, 3.0, 5.0, 8.0, 12.0, 18.0, 26.0, 40.0};
constexpr std::size_t kTailPanelCount = std::size(kTailPanels) - 1;
using TailRule = Legendre<10>;

struct TailNodes {
  double half;
  std::array<double, 5> below, above;          // the panel's centre ∓ half·x_j
  std::array<double, 5> exp_below, exp_above;  // e^{−τ} there
};

TailNodes tail_nodes(double a, double b) {
  TailNodes n;
  const double centre = 0.5 * (a + b);
  n.half = 0.5 * (b - a);
  for (std::size_t j = 0; j < n.below.size(); ++j) {
    n.below[j] = centre - n.half * TailRule::x()[j];
    n.above[j] = centre + n.half * TailRule::x()[j];
    n.exp_below[j] = std::exp(-n.below[j]);
    n.exp_above[j] = std::exp(-n.above[j]);
  }
  return n;
}

const auto kWholeTailPanels = [] {
  static_assert(std::tuple_size_v<std::remove_cvref_t<decltype(TailRule::x())>> == 5);
  std::array<TailNodes, kTailPanelCount> t;
  for (std::size_t p = 0; p < t.size(); ++p) t[p] = tail_nodes(kTailPanels[p], kTailPanels[p + 1]);
  return t;
}();

double far_edge_tail(double h_sq, double lo, double hi) {
  const auto& w = TailRule::w();
  const double tau_end = 0.5 * (hi - lo) * (hi + lo);
  auto f = [&](double tau, double exp_minus_tau) {
    const double s_sq = lo * lo + 2.0 * tau;
    return exp_minus_tau / ((h_sq + s_sq) * std::sqrt(s_sq));
  };
  auto panel = [&](const TailNodes& n) {
    double sum = 0.0;
    for (std::size_t j = 0; j < w.size(); ++j) sum += w[j] * (f(n.below[j], n.exp_below[j]) + f(n.above[j], n.exp_above[j]));
    return n.half * sum;
  };
  double sum = 0.0;
  std::size_t p = 0;
  for (; p < kTailPanelCount && kTailPanels[p + 1] <= tau_end; ++p) sum += panel(kWholeTailPanels[p]);
  if (p < kTailPanelCount && kTailPanels[p] < tau_end) sum += panel(tail_nodes(kTailPanels[p], tau_end));  // the one τ_end cuts
  return sum;
}

// Near-form flux through a long edge, closed form: [atan x − 2π T(|h|, x)], x = s/|h|.
double near_edge_m0(double h, double sa, double sb) {
  const double ah = std::abs(h);
  if (ah <= 1e-14 * std::max(std::abs(sa), std::abs(sb))) return 0.0;  // edge through the centre
  const double xa = sa / ah, xb = sb / ah;
  return std::copysign((std::atan(xb) - std::atan(xa)) - kTwoPi * (owens_t(ah, xb) - owens_t(ah, xa)), h);
}

// Far-form flux through a long edge: −h ∫ e^{shift − (h² + s²)/2} / (h² + s²) ds.
double far_edge_m0(double h, double sa, double sb, double shift) {
  if (h == 0.0) return 0.0;
  const double ah = std::abs(h);
  const bool straddles = sa < 0.0 && sb > 0.0;
  const double lo = sa >= 0.0 ? sa : -sb, hi = sa >= 0.0 ? sb : -sa;
  if ((straddles || lo <= 2.0) && ah < 36.0) {
    const double owen = owens_t(ah, sb / ah) - owens_t(ah, sa / ah);  // ~e^{−h²/2}: a normal number
    return -std::copysign(kTwoPi * (shift == 0.0 ? owen : std::exp(shift) * owen), h);
  }
  if (straddles || lo <= 2.0) {
    // |h| >= 36: 1/(h² + s²) is all but constant where e^{−s²/2} lives, so unit Gauss–Legendre
    // panels over [sa, sb] ∩ [−12, 12] are exact to rounding (the rest is below e^{−72}).
    const auto& x = Legendre<10>::x();
    const auto& w = Legendre<10>::w();
    const double from = std::max(sa, -12.0), to = std::min(sb, 12.0);
    const int panels = std::max(1, static_cast<int>(std::ceil(to - from)));
    const double half = 0.5 * (to - from) / panels;
    double sum = 0.0;
    for (int p = 0; p < panels; ++p) {
      const double c = from + (2 * p + 1) * half;
      for (std::size_t j = 0; j < x.size(); ++j)
        for (const double s : {c - half * x[j], c + half * x[j]}) sum += w[j] * std::exp(-0.5 * s * s) / (h * h + s * s);
    }
    return -h * std::exp(shift - 0.5 * h * h) * half * sum;
  }
  // Both ends beyond s = 2 on one side of the foot point: T(h, ·) is flat there and its
  // difference would cancel; integrate the tail directly instead.
  return -h * std::exp(shift - 0.5 * (h * h + lo * lo)) * far_edge_tail(h * h, lo, hi);
}

// At squared radius z = ρ²: the Gaussian g = e^{shift − z/2}, and the radial flux density f with
// F = f·u the near form (f = (1 − g)/z, smooth; shift = 0) or the far form (f = −g/z, z >= 1 there).
struct RadialTerms {
  double g, f;
};
inline RadialTerms radial_terms(double z, bool far, double shift) {
  if (far) {
    const double g = std::exp(shift - 0.5 * z);
    return {g, -g / z};
  }
  const double em1 = std::expm1(-0.5 * z);  // one call gives both terms to full precision
  return {1.0 + em1, z > 1e-30 ? -em1 / z : 0.5};
}

// Terms of a short edge, all from one set of Gauss–Legendre nodes in s: the flux of the near form
// h ψ(z), ψ(z) = (1 − e^{−z/2})/z (entire), or of the far form −h e^{−z/2}/z (z >= 1 there), with
// z = h² + s², and ∫g ds, ∫s g ds. "Short" means p = len · max(1, ρ_max) <= 1: every integrand then
// varies by at most e-fold along the edge, so 5 nodes (p <= 0.3) or 7 nodes are exact to rounding
// (Gauss–Legendre error for e^{cx}, |c| <= p/2: below 1e-17) where it is also analytic well
// beyond the edge (see add_segment for the far form's poles), and, unlike a difference of Owen's
// T values, keep every digit of the tiny flux of a tiny edge.
template <int N>
void short_edge(double h, double sa, double sb, bool far, double shift, double& m0, double& e0, double& e1) {
  const auto& x = Legendre<N>::x();
  const auto& w = Legendre<N>::w();
  const double c = 0.5 * (sa + sb), half = 0.5 * (sb - sa);
  double flux = 0.0, mass = 0.0, moment = 0.0;
  auto node = [&](double s, double weight) {
    const RadialTerms r = radial_terms(h * h + s * s, far, shift);
    flux += weight * r.f;
    mass += weight * r.g;
    moment += weight * s * r.g;
  };
  for (std::size_t j = 0; j < x.size(); ++j) {
    if (x[j] == 0.0) {
      node(c, w[j]);
    } else {
      node(c - half * x[j], w[j]);
      node(c + half * x[j], w[j]);
    }
  }
  m0 = h * half * flux;
  e0 = half * mass;
  e1 = half * moment;
}

void add_segment(const Vec2& a, const Vec2& b, bool far, double shift, Vec6& acc) {
  const Vec2 d = b - a;
  const double len = d.norm();
  if (len == 0.0) return;
  const Vec2 t = d / len;
  const Vec2 n(t.y(), -t.x());  // outward for a counter-clockwise boundary
  const double h = a.dot(n), sa = a.dot(t), sb = sa + len;
  const double p = len * std::max(1.0, std::sqrt(h * h + std::max(sa * sa, sb * sb)));
  // The far form's flux −h e^{−z/2}/z has poles at s = ±i|h|, as near the edge as the centre is
  // (distance d >= 1): Gauss–Legendre also needs the edge short against d, len <= 0.08 d for 5
  // nodes and <= 0.25 d for 7 (measured within 4e-16 of the flux; at d ≈ 1, p alone let 5 nodes
  // err by 1e-11 and 7 by 1e-9). The near form's ψ is entire.
  const double foot = sa > 0.0 ? sa : (sb < 0.0 ? sb : 0.0);
  const double d_sq = far ? h * h + foot * foot : std::numeric_limits<double>::infinity();
  double m0, e0, e1;  // flux, ∫ g ds, ∫ s g ds
  if (p <= 0.3 && len * len <= 0.0064 * d_sq) {
    short_edge<5>(h, sa, sb, far, shift, m0, e0, e1);
  } else if (p <= 1.0 && len * len <= 0.0625 * d_sq) {
    short_edge<7>(h, sa, sb, far, shift, m0, e0, e1);
  } else {
    m0 = far ? far_edge_m0(h, sa, sb, shift) : near_edge_m0(h, sa, sb);
    // e^{−h²/2} (e^{−sa²/2} − e^{−sb²/2}), factored on the end nearer the foot so the exponent
    // handed to expm1 is never positive (no overflow, no lost digits).
    const double spread = 0.5 * len * (sa + sb);  // (sb² − sa²) / 2
    if (shift == 0.0) {
      const double eh = std::exp(-0.5 * h * h);
      e0 = eh * gauss_line(sa, sb);
      e1 = spread >= 0.0 ? -eh * std::exp(-0.5 * sa * sa) * std::expm1(-spread)
                         : eh * std::exp(-0.5 * sb * sb) * std::expm1(spread);
    } else {  // one exponential each: e^{shift − z/2} <= 1 on the boundary, its factors need not be
      e0 = shifted_gauss_line(h, sa, sb, shift);
      e1 = spread >= 0.0 ? -std::exp(shift - 0.5 * (h * h + sa * sa)) * std::expm1(-spread)
                         : std::exp(shift - 0.5 * (h * h + sb * sb)) * std::expm1(spread);
    }
  }
  const Vec2 ug = h * e0 * n + e1 * t;  // ∫ u g ds
  acc(0) += m0;
  acc(1) -= t.y() * e0;
  acc(2) += t.x() * e0;
  acc(3) += t.y() * ug.x();
  acc(4) += t.x() * ug.y();
  acc(5) += t.y() * ug.y();
}

// Arc of the circle (c, r) from angle θ0 over sweep, in u-space u(θ) = u_c + e0 cos θ + e1 sin θ.
// A short arc (length_u · max(1, ρ_max) <= 1) takes fixed 8-point panels of at most π/4, on which
// both the Gaussian and cos/sin are polynomial to rounding; a long one adaptive Gauss–Kronrod.
void add_arc(const Vec2& u_centre, const Vec2& e0, const Vec2& e1, double theta0, double sweep, bool far,
             double shift, double length_u, double rho_max, Vec6& acc) {
  auto integrand = [&](double c, double s) {  // at the angle with cosine c and sine s
    const Vec2 u = u_centre + c * e0 + s * e1;
    const Vec2 du = -s * e0 + c * e1;
    const auto [g, f] = radial_terms(u.squaredNorm(), far, shift);  // F·n ds / dθ = f · u×du
    Vec6 v;
    v << f * cross(u, du), -g * du.y(), g * du.x(), u.x() * g * du.y(), u.y() * g * du.x(), u.y() * g * du.y();
    return v;
  };
  if (length_u * std::max(1.0, rho_max) > 1.0) {
    auto at_angle = [&](double theta) { return integrand(std::cos(theta), std::sin(theta)); };
    acc += internal::integrate_gauss_kronrod<6>(at_angle, theta0, theta0 + sweep, kArcRelTol);
    return;
  }
  // Node angles mid ± δ_j; cos/sin by rotating the panel midpoint, so one sincos per panel.
  const auto& x = Legendre<8>::x();
  const auto& w = Legendre<8>::w();
  const int panels = std::max(1, static_cast<int>(std::ceil(sweep / (0.25 * std::numbers::pi))));
  const double half = 0.5 * sweep / panels;
  std::array<double, 4> cos_d, sin_d;
  for (std::size_t j = 0; j < 4; ++j) {
    cos_d[j] = std::cos(half * x[j]);
    sin_d[j] = std::sin(half * x[j]);
  }
  for (int k = 0; k < panels; ++k) {
    const double mid = theta0 + (2 * k + 1) * half;
    const double cm = std::cos(mid), sm = std::sin(mid);
    Vec6 panel = Vec6::Zero();
    for (std::size_t j = 0; j < 4; ++j) {
      panel += w[j] * (integrand(cm * cos_d[j] + sm * sin_d[j], sm * cos_d[j] - cm * sin_d[j]) +
                       integrand(cm * cos_d[j] - sm * sin_d[j], sm * cos_d[j] + cm * sin_d[j]));
    }
    acc += half * panel;
  }
}

double distance_to_segment(const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len_sq = d.squaredNorm();
  const double t = len_sq > 0.0 ? std::clamp((q - a).dot(d) / len_sq, 0.0, 1.0) : 0.0;
  return (a + t * d - q).norm();
}

// Distance from the origin to the triangle (a, b, c).
double distance_to_triangle(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double ab = cross(b - a, -a), bc = cross(c - b, -b), ca = cross(a - c, -c);
  if ((ab >= 0.0 && bc >= 0.0 && ca >= 0.0) || (ab <= 0.0 && bc <= 0.0 && ca <= 0.0)) return 0.0;
  return std::min({distance_to_segment(Vec2::Zero(), a, b), distance_to_segment(Vec2::Zero(), b, c),
                   distance_to_segment(Vec2::Zero(), c, a)});
}

// Lower bound on the distance from the origin of u-space to the arc u(θ) = u_c + e0 cos θ + e1 sin θ,
// θ from theta0 over sweep. Each sub-arc of angle δ lies in the triangle of its ends and the
// point where its end tangents meet, and an affine map keeps that; the triangles stray at most
// radius_u (1/cos(δ/2) − 1) ≈ radius_u δ²/8 from the arc, so δ <= √(0.4 / radius_u) keeps the
// bound within 0.05 of the distance.
double arc_clearance_u(const Vec2& u_c, const Vec2& e0, const Vec2& e1, double theta0, double sweep, double radius_u) {
  const double widest = std::min(0.25 * std::numbers::pi, std::sqrt(0.4 / std::max(radius_u, 1e-300)));
  const int parts = std::min(512, std::max(1, static_cast<int>(std::ceil(sweep / widest))));
  const double delta = sweep / parts, apex = 1.0 / std::cos(0.5 * delta);
  auto at = [&](double theta, double scale) { return u_c + scale * (std::cos(theta) * e0 + std::sin(theta) * e1); };
  double clearance = std::numeric_limits<double>::infinity();
  Vec2 start = at(theta0, 1.0);
  for (int k = 0; k < parts; ++k) {
    const Vec2 end = at(theta0 + (k + 1) * delta, 1.0);
    clearance = std::min(clearance, distance_to_triangle(start, at(theta0 + (k + 0.5) * delta, apex), end));
    start = end;
  }
  return clearance;
}

// Lower bound on the distance in u-space (Mahalanobis units) from the Gaussian centre to the
// boundary: exact for straight pieces, within 0.05 for arcs.
double boundary_clearance_u(const geometry::Cell& cell, const Gaussian& gaussian) {
  const Eigen::Matrix2d& L_inv = gaussian.cholesky_inverse();
  const Vec2& mu = gaussian.mean_W();
  const Vec2 u_c = L_inv * (cell.center_W - mu);
  const double r = cell.radius_m, radius_u = r / gaussian.sigma_min();
  const Vec2 e0 = r * L_inv.col(0), e1 = r * L_inv.col(1);
  if (cell.full_disk) return arc_clearance_u(u_c, e0, e1, 0.0, kTwoPi, radius_u);
  double clearance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < cell.piece_count(); ++k) {
    if (cell.is_arc(k)) {
      const Vec2 from = cell.piece_start(k) - cell.center_W;
      clearance = std::min(clearance, arc_clearance_u(u_c, e0, e1, std::atan2(from.y(), from.x()),
                                                      geometry::arc_sweep(cell, k), radius_u));
    } else {
      const Vec2 ua = L_inv * (cell.piece_start(k) - mu), ub = L_inv * (cell.piece_end(k) - mu);
      clearance = std::min(clearance, distance_to_segment(Vec2::Zero(), ua, ub));
    }
  }
  return clearance;
}

// ∫‖q − o‖² g over the cell by tensor Gauss–Legendre on the fan from o: triangles (o, a, b) by
// the Duffy map q = s((1 − t) a + t b), sectors in polar coordinates, each split into
// panels of 8 × 8 nodes. Used for the polar moment when the Green's-theorem
// route would subtract terms of size (1 + ‖u_o‖²)·m0 to leave one of size diam_u²·m0. With
// panels >= diam_u · max(1, ρ_max) / 4 the exponent changes by at most 4 across a panel, where
// 8-point Gauss–Legendre integrates e^{cx}, |c| <= 2 on [−1, 1], to 2e-13 (error term
// c¹⁶/16! · 2¹⁷(8!)⁴/(17 (16!)²)); the panels' errors do not add up beyond that relative bound.
double fan_polar_moment(const geometry::Cell& cell, const Vec2& w, const Eigen::Matrix2d& L_inv, const Eigen::Matrix2d& LtL,
                        int panels, double shift) {
  const auto& x = Legendre<8>::x();
  const auto& wt = Legendre<8>::w();
  std::array<double, 8> node, weight;  // on [0, 1]
  for (std::size_t j = 0; j < 4; ++j) {
    node[j] = 0.5 * (1.0 - x[j]);
    node[7 - j] = 0.5 * (1.0 + x[j]);
    weight[j] = weight[7 - j] = 0.5 * wt[j];
  }
  // ∫∫ over [0,1]² of f(a, b) on na × nb panels.
  auto square = [&](int na, int nb, auto&& f) {
    double sum = 0.0;
    for (int pa = 0; pa < na; ++pa)
      for (int pb = 0; pb < nb; ++pb)
        for (std::size_t i = 0; i < 8; ++i)
          for (std::size_t j = 0; j < 8; ++j)
            sum += weight[i] * weight[j] * f((pa + node[i]) / na, (pb + node[j]) / nb);
    return sum / (na * nb);
  };
  auto integrand = [&](const Vec2& q) {
    const Vec2 v = L_inv * q;
    return v.dot(LtL * v) * std::exp(shift - 0.5 * (w + v).squaredNorm());
  };
  auto sector = [&](double theta0, double sweep) {
    const double r = cell.radius_m;
    // At most π/8 of angle per panel: over a long sweep θ ↦ cos θ is far from a polynomial.
    const int angular = std::max(panels, static_cast<int>(std::ceil(sweep / (std::numbers::pi / 8))));
    return sweep * r * r * square(angular, panels, [&](double a, double b) {
             const double theta = theta0 + sweep * a;
             return b * integrand(r * b * Vec2(std::cos(theta), std::sin(theta)));
           });
  };
  if (cell.full_disk) return sector(0.0, 2.0 * std::numbers::pi);
  double total = 0.0;
  for (std::size_t k = 0; k < cell.piece_count(); ++k) {
    const Vec2 a = cell.piece_start(k) - cell.center_W, b = cell.piece_end(k) - cell.center_W;
    if (cell.is_arc(k)) {
      total += sector(std::atan2(a.y(), a.x()), geometry::arc_sweep(cell, k));
    } else {
      total +=
          cross(a, b) * square(panels, panels, [&](double s, double t) { return s * integrand(s * ((1.0 - t) * a + t * b)); });
    }
  }
  return total;
}

}  // namespace

namespace internal {

double cell_reach(const geometry::Cell& cell) {
  if (cell.has_arcs()) return cell.radius_m;
  double reach_sq = 0.0;
  for (const Vec2& v : cell.vertices_W) reach_sq = std::max(reach_sq, (v - cell.center_W).squaredNorm());
  return std::sqrt(reach_sq);
}

CellMoments gaussian_moments(const geometry::Cell& cell, double reach_m, const Gaussian& gaussian, bool with_polar) {
  CellMoments out;
  out.origin_W = cell.center_W;
  if (cell.empty() || gaussian.weight() == 0.0) return out;
  // Near or far form: first a cheap bound from the cell's reach around its centre (in units of
  // the widest σ, a lower bound on the Mahalanobis distance), the exact clearance only when that
  // bound is not decisive. A cell is skipped when w e^{−c²/2} π reach², a bound on its mass,
  // rounds to zero.
  const double log_weight = gaussian.log_weight();
  const double log_area = std::log(std::numbers::pi * std::max(reach_m * reach_m, 1e-300));
  const auto negligible = [&](double c) { return log_weight - 0.5 * c * c + log_area < kLogNegligible; };
  double clearance = ((gaussian.mean_W() - cell.center_W).norm() - reach_m) / gaussian.sigma_max();
  bool far = clearance >= kFarBoundary;  // centre outside the reach, hence outside the cell
  if (far && negligible(clearance)) return out;
  if (!far || log_weight > 0.0) {  // a heavy component earns the exact clearance for its shift
    const double exact = boundary_clearance_u(cell, gaussian);
    const bool centre_inside = !far && geometry::cell_contains(cell, gaussian.mean_W());
    if (!centre_inside && negligible(exact)) return out;
    far = !centre_inside && exact >= kFarBoundary;
    if (!centre_inside) clearance = std::max(clearance, exact);
  }
  // e^{shift} on every far-form term, at most e^{c²/2} so that nothing overflows; taken back
  // from the weight. Only a weight above 1 needs one.
  const double shift = far ? std::clamp(log_weight, 0.0, 0.5 * clearance * clearance) : 0.0;

  const Eigen::Matrix2d& L = gaussian.cholesky();
  const Eigen::Matrix2d& L_inv = gaussian.cholesky_inverse();
  const Vec2& mu = gaussian.mean_W();
  Vec6 acc = Vec6::Zero();
  const Vec2 u_centre = L_inv * (cell.center_W - mu);
  const double arc_radius = std::isfinite(cell.radius_m) ? cell.radius_m : 0.0;  // unlimited: no arcs
  const Vec2 e0 = arc_radius * L_inv.col(0), e1 = arc_radius * L_inv.col(1);
  const double radius_u = arc_radius / gaussian.sigma_min();  // bounds on the arcs in u-space
  const double rho_max = u_centre.norm() + radius_u;
  if (cell.full_disk) {
    add_arc(u_centre, e0, e1, 0.0, kTwoPi, far, shift, radius_u * kTwoPi, rho_max, acc);
  } else {
    for (std::size_t k = 0; k < cell.piece_count(); ++k) {
      if (cell.is_arc(k)) {
        const Vec2 from = cell.piece_start(k) - cell.center_W;
        const double sweep = geometry::arc_sweep(cell, k);
        add_arc(u_centre, e0, e1, std::atan2(from.y(), from.x()), sweep, far, shift, radius_u * sweep, rho_max, acc);
      } else {
        // Vertices as u_centre + L⁻¹(q − o): every vertex shares the one rounding of u_centre
        // (a rigid shift), so the cell's shape keeps its digits even far out in the tails.
        add_segment(u_centre + L_inv * (cell.piece_start(k) - cell.center_W),
                    u_centre + L_inv * (cell.piece_end(k) - cell.center_W), far, shift, acc);
      }
    }
  }
  // With the far form the flux misses the 2π of a centre inside; far implies outside, so nothing.
  const double m0 = acc(0);
  const Vec2 m1(acc(1), acc(2));
  Eigen::Matrix2d m2;
  m2 << m0 - acc(3), -acc(5), -acc(5), m0 + acc(4);

  const double weight = shift == 0.0 ? gaussian.weight() : std::exp(log_weight - shift);
  const double jacobian = weight * gaussian.cholesky_determinant();
  const Vec2 delta = mu - out.origin_W;
  const Vec2 L_m1 = L * m1;
  out.mass = jacobian * m0;
  out.first = jacobian * (delta * m0 + L_m1);
  if (!with_polar) return out;
  // Green's route subtracts terms of size (1 + |u_o|²) m0 to leave one of size diam_u² m0; when
  // that would cost more than two digits, integrate the polar moment directly on the fan instead.
  // (Measured: the route's error grows as about 1e-13 × the cancellation factor, so two digits
  // keep 1e-11; the fan costs up to 16² panels of 64 nodes, so it is kept for where it is needed.)
  double extent_u = 0.0;
  for (const Vec2& v : cell.vertices_W) extent_u = std::max(extent_u, (L_inv * (v - cell.center_W)).norm());
  if (cell.has_arcs()) extent_u = std::max(extent_u, cell.radius_m / gaussian.sigma_min());
  const double reach_u = u_centre.norm() + extent_u;
  const double cancellation = (1.0 + u_centre.squaredNorm()) / std::max(extent_u * extent_u, 1e-300);
  const double panels = std::ceil(extent_u * std::max(1.0, reach_u) / 4.0);  // see fan_polar_moment
  if (cancellation > 100.0 && panels <= 16.0) {
    out.second = weight * fan_polar_moment(cell, u_centre, L_inv, L.transpose() * L, static_cast<int>(panels), shift);
  } else {
    out.second = jacobian * (delta.squaredNorm() * m0 + 2.0 * delta.dot(L_m1) + (L * m2 * L.transpose()).trace());
  }
  return out;
}

}  // namespace internal

CellMoments gaussian_moments(const geometry::Cell& cell, const Gaussian& gaussian, bool with_polar) {
  return internal::gaussian_moments(cell, internal::cell_reach(cell), gaussian, with_polar);
}

}  // namespace voroswarm::density
