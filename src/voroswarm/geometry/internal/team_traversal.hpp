#pragma once
// The team traversal with its prefetch schedule exposed, for the module's own tests.
#include <cstddef>
#include <functional>
#include <span>

#include "voroswarm/geometry/team_cells.hpp"

namespace voroswarm::geometry::internal {

/// Announcements come in batches of this many agents, one batch ahead: a prefetch of a scattered
/// address stalls on its page walk (4 KiB pages), and a batch in a row overlaps the walks.
inline constexpr std::size_t kAnnounceBatch = 16;

/// for_each_team_cell, calling upcoming(j) kAnnounceBatch to 2·kAnnounceBatch − 1 visits before
/// agent j's visit (before any visit for the first kAnnounceBatch agents).
void for_each_team_cell_announcing(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                                   TeamCellsWorkspace& workspace, const std::function<void(std::size_t, const Cell&)>& visit,
                                   const std::function<void(std::size_t)>& upcoming);

}  // namespace voroswarm::geometry::internal
