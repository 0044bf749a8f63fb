#pragma once
// What one agent does each control tick, from its LocalView only (docs/architecture.md, "the one
// rule"): build its limited cell, integrate the density over it, steer to the centroid.
#include <cstdint>
#include <vector>

#include "voroswarm/coverage/control_law.hpp"
#include "voroswarm/density/moments.hpp"
#include "voroswarm/geometry/limited_cell.hpp"

namespace voroswarm::coverage {

/// Everything agent i knows at a tick: its own position estimate and the neighbours it heard,
/// each with the time it said what is known of it (parallel arrays).
struct LocalView {
  std::int32_t self_id = 0;                    ///< the agent's own id
  Vec2 p_W = Vec2::Zero();                     ///< own position estimate, world frame [m]
  double t_s = 0.0;                            ///< time of that estimate [s]
  std::vector<geometry::NeighbourPosition> neighbours;   ///< last known neighbour positions, world frame [m]
  std::vector<double> neighbour_stamps_s;      ///< when each sent what is known of it [s]
};

enum class TargetKind : std::uint8_t {
  density_centroid,  ///< C of eq. (2.7)
  area_centroid,     ///< the cell carries no density mass: spread out geometrically instead
  none,              ///< the cell is empty (agent outside Q, behind its neighbours): hold still
};

struct CoverageCommand {
  Vec2 velocity_W = Vec2::Zero();  ///< u, world frame (eqs. 2.8, 4.2) [m/s]
  Vec2 target_W = Vec2::Zero();    ///< the point steered to, world frame [m]
  TargetKind target = TargetKind::none;  ///< what target_W is
  double mass = 0.0;               ///< M of the cell (eq. 2.7) [φ·m²]
  double area_m2 = 0.0;            ///< area of the cell [m²]
};

/// The coverage mission as every agent knows it.
struct CoverageProblem {
  const geometry::ConvexPolygon* domain = nullptr;  ///< Q, world frame [m]
  const density::Density* density = nullptr;        ///< φ as the agent believes it
  double range_m = geometry::kUnlimitedRange;        ///< sensing range r (eq. 4.23) [m]
  ControlLawParams law;                              ///< eqs. (2.8), (4.1)–(4.2)
};

/// Target point of a cell: its density centroid when the density mass is a normal positive
/// number, else its area centroid (so agents where φ vanishes still spread out), else none.
TargetKind choose_target(const density::CellMoments& density_moments, const density::CellMoments& area_moments, Vec2& target_W);

/// One agent's tick. `cell` and `workspace` are the agent's reusable buffers.
CoverageCommand agent_step(const CoverageProblem& problem, const LocalView& view, geometry::CellWorkspace& workspace,
                           geometry::Cell& cell);

/// The same from a cell already built (the simulator's fast path builds all cells at once).
CoverageCommand command_for_cell(const CoverageProblem& problem, const Vec2& p_W, const geometry::Cell& cell);

}  // namespace voroswarm::coverage
