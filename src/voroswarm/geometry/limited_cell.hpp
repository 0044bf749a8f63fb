#pragma once
// One agent's cell from local information only (thesis 2.1, eq. 4.23): V_i ∩ Q ∩ B(p_i, r),
// built by clipping Q against the bisectors of the neighbours the agent knows about. A neighbour
// farther than 2r cannot touch B(p_i, r), and one farther than twice the farthest vertex of the
// current polygon cannot cut it, so neighbours are visited nearest first and the rest skipped.
#include <cstdint>
#include <memory>
#include <span>

#include "voroswarm/geometry/cell.hpp"
#include "voroswarm/geometry/convex_polygon.hpp"

namespace voroswarm::geometry {

struct NeighbourPosition {
  std::int32_t id = 0;       ///< the neighbour's agent id (labels the bisector edge)
  Vec2 p_W = Vec2::Zero();   ///< its position as the agent knows it [m]
};

/// Buffers build_cell() reuses from call to call, so that a steady-state call does not allocate.
/// A copy starts with empty buffers of its own.
class CellWorkspace {
 public:
  CellWorkspace();
  ~CellWorkspace();
  CellWorkspace(CellWorkspace&&) noexcept;
  CellWorkspace& operator=(CellWorkspace&&) noexcept;
  CellWorkspace(const CellWorkspace&);
  CellWorkspace& operator=(const CellWorkspace&);

  struct Buffers;  ///< defined where build_cell() is
  Buffers& buffers() { return *buffers_; }

 private:
  std::unique_ptr<Buffers> buffers_;
};

/// Length below which two points are the same point, for a problem of this size [m].
double geometric_tolerance(const ConvexPolygon& domain, const Vec2& p_W);

/// Agent self_id at p_W; range_m > 0, or kUnlimitedRange for V_i ∩ Q. An agent outside Q gets
/// V_i ∩ Q ∩ B (possibly empty); coincident neighbours are split deterministically by id.
void build_cell(const ConvexPolygon& domain, std::int32_t self_id, const Vec2& p_W,
                std::span<const NeighbourPosition> neighbours, double range_m, CellWorkspace& workspace,
                Cell& cell);

}  // namespace voroswarm::geometry
