#pragma once
// Mixture moments over a cell that is small against the Gaussians, by Taylor expansion about an
// origin c (the cell centre, or for a polygon the centre of its bounding box when that is nearer
// its vertices). With u_c = L⁻¹(c − μ), b = Σ⁻¹(c − μ) and δ = q − c, each component is
//   φ_k(c + δ) = a_k exp(Q(δ)),   a_k = w_k e^{−|u_c|²/2},   Q(δ) = −bᵀδ − ½ δᵀΣ⁻¹δ,
// and exp(Q) is replaced by its Taylor polynomial of total degree d_k in δ. The polynomials of all
// components add into one, whose integrals are sums of the cell's monomial moments: geometry only,
// computed once per cell (monomial_moments.hpp). No exponential is evaluated inside the cell.
//
// Error bound (majorant series). On the cell |δ| <= R, so |bᵀδ| <= ℓ = |u_c| R / σ_min and
// ½ δᵀΣ⁻¹δ <= s = ½ (R / σ_min)². The degree-m part of exp(Q) is then at most f_m, the t^m
// coefficient of exp(ℓ t + s t²), so truncating after degree d errs by at most τ_d = Σ_{m>d} f_m
// pointwise, while every component is at least a_k e^{−ℓ−s} there, and on average over the cell at
// least e^{mean of its log} (Jensen's inequality; from the cell's moments up to degree 2, which
// spares the factor e^{−ℓ} on a component's flank). A component is expanded to the lowest d_k with
// a_k τ_{d_k} <= tol / K · e^{L*} (K components, L* = the largest log lower bound of a component's
// mean), so the mass is within tol of exact relative to the whole mixture; the first moment within R·tol
// (centroid error below tol of the cell's reach) and the polar moment, whose lower bound is
// A²/2π for area A times the pointwise floor (the mean does not bound a |δ|²-weighted integral),
// within tol after the factor 2πR²/A. For isotropic and axis-aligned components
// a second bound (Cramér's inequality on the Hermite coefficients, taylor_moments.cpp) does not
// grow with |u_c|; the lower of the two degrees is taken. Rounding is bounded beside it, with its
// own share kRoundingTolerance = 1e-11. Components that need more than kMaxTaylorDegree (cells
// larger than about one σ in reach) are left to the exact kernel.
#include <cstddef>
#include <cstdint>

#include "voroswarm/density/internal/monomial_moments.hpp"
#include "voroswarm/density/moments.hpp"

namespace voroswarm::density::internal {

inline constexpr int kMaxTaylorDegree = kMaxMonomialDegree - 2;
/// Bound on the relative truncation error; with rounding's share (1e-11) within the 1e-10 the
/// moments promise.
inline constexpr double kTaylorTolerance = 8e-11;
/// Components beyond the first 64 always take the exact kernel (one bit each in covers()).
inline constexpr std::size_t kMaxExpandedComponents = 64;

/// The cell's offset and spread about the expansion origin o, for area A: δ̄ = ∫(q − o) / A and
/// S = ∫(q − o)(q − o)ᵀ / A.
struct CellSpread {
  Vec2 mean = Vec2::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
};

class TaylorMixture {
 public:
  /// Expands what it can of density's Gaussians over the cell (reach_m = cell_reach(cell)); the
  /// uniform part is not included.
  TaylorMixture(const geometry::Cell& cell, double reach_m, const Density& density, bool with_polar);

  /// Gaussian k is accounted for in moments() (expanded, or negligible against the rest).
  bool covers(std::size_t k) const { return k < kMaxExpandedComponents && (covered_ >> k & 1u) != 0; }
  /// Every one of the first `count` Gaussians is covered.
  bool covers_all(std::size_t count) const {
    return count <= kMaxExpandedComponents &&
           (count == kMaxExpandedComponents ? covered_ == ~std::uint64_t{0} : covered_ == (std::uint64_t{1} << count) - 1);
  }
  /// Moments of the covered Gaussians, about the cell centre.
  const CellMoments& moments() const { return moments_; }
  /// Total degree of the expansion used, or −1 when no Gaussian is expanded.
  int degree() const { return degree_; }
  /// uniform_moments(cell), known when the polar bound needed it (with_polar) or, to rounding, as
  /// a by-product of the expansion (degree() >= 0; polar part only with_polar).
  bool area_known() const { return area_known_; }
  const CellMoments& area_moments() const { return area_; }

 private:
  // Chooses each component's degree and adds its scaled Taylor polynomial to coefficients.
  // fan_ratio() gives max(1, the fan's total |area| / A), computed on first call; mean_spread() the
  // cell's spread about c for the mean floor of the mass's budget (nothing: the pointwise floor
  // alone), asked for only where that floor can matter.
  template <class MeanSpread, class FanRatio>
  void expand(const Vec2& c, double reach_m, const Density& density, double polar_factor, MeanSpread& mean_spread,
              FanRatio& fan_ratio, MonomialTable& coefficients);

  std::uint64_t covered_ = 0;
  int degree_ = -1;
  bool area_known_ = false;
  CellMoments moments_, area_;
};

}  // namespace voroswarm::density::internal
