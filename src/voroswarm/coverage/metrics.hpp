#pragma once
// The observer's metrics of a team configuration P (thesis 3.3 and 5.3.2.3). Only the observer,
// which sees every true position, computes these; no agent does.
//   H (3.1)      = −Σ_i ∫_{V̄_i} ‖q − p_i‖² φ    over range-unlimited cells V̄_i in Q
//   A (3.2)      = Σ_i ∫_{V_i} φ / ∫_Q φ       over limited cells V_i = V̄_i ∩ B(p_i, r)
//   E (3.3)      = Σ_i |V_i| / (n π r²)        (undefined for unlimited range)
//   E_CVT (5.14) = Σ_i ‖p_i − C_i‖             with C_i the centroid of the limited cell
#include <optional>
#include <span>
#include <vector>

#include "voroswarm/density/density.hpp"
#include "voroswarm/geometry/cell.hpp"
#include "voroswarm/geometry/convex_polygon.hpp"
#include "voroswarm/geometry/team_cells.hpp"

namespace voroswarm::coverage {

struct AgentCellSummary {
  double area_m2 = 0.0;            ///< |V_i| [m²]
  double mass = 0.0;               ///< ∫_{V_i} φ, M_i of eq. (2.7) [φ·m²]
  Vec2 centroid_W = Vec2::Zero();  ///< density centroid, or area centroid if the mass is 0 [m]
  bool empty = false;              ///< the cell is empty (agent outside Q, behind its neighbours)
};

struct CoverageMetrics {
  double H = 0.0;           ///< eq. (3.1), ≤ 0 [φ·m⁴]
  double A = 0.0;           ///< eq. (3.2), the covered share of ∫_Q φ, in [0, 1]
  std::optional<double> E;  ///< eq. (3.3), in [0, 1]; nullopt when the range is unlimited
  double cvt_error_m = 0.0; ///< E_CVT of eq. (5.14) [m]
  std::vector<AgentCellSummary> agents;  ///< limited cells, in input order
};

/// Every agent's limited cell V_i ∩ Q ∩ B(p_i, r) summarized (area, mass, centroid: the target of
/// its command) from the positions of the whole team, out[i] for positions_W[i], no cell stored:
/// the batch call of the Python bindings. The workspace is kept between calls as in a loop.
void summarize_team_cells(const geometry::ConvexPolygon& domain, const density::Density& density, std::span<const Vec2> positions_W,
                          double range_m, geometry::TeamCellsWorkspace& workspace, std::span<AgentCellSummary> out,
                          parallel::ThreadPool* pool = nullptr);

/// Reusable observer: keeps its cell buffers between calls, and ∫_Q φ, which does not change.
class CoverageObserver {
 public:
  CoverageObserver(const geometry::ConvexPolygon& domain, const density::Density& density, double range_m);

  /// The metrics of the team at positions_W. With a pool the agents' cells and moments are shared
  /// out over its threads and summed afterwards in agent order: the same bytes for any count.
  const CoverageMetrics& evaluate(std::span<const Vec2> positions_W, parallel::ThreadPool* pool = nullptr);
  double domain_mass() const { return domain_mass_; }
  /// Measure from now on under this density (a time-varying φ at the next instant); ∫_Q φ with it.
  void set_density(const density::Density& density);

 private:
  geometry::ConvexPolygon domain_;
  density::Density density_;
  double range_m_;
  double domain_mass_ = 0.0;
  std::vector<geometry::Cell> unlimited_, limited_;
  std::vector<double> polar_moment_;  // each agent's ∫_{V̄_i} ‖q − p_i‖² φ, for H
  geometry::TeamCellsWorkspace team_workspace_;
  CoverageMetrics metrics_;
};

}  // namespace voroswarm::coverage
