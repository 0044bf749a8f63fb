#include "voroswarm/geometry/team_cells.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>

#include "voroswarm/geometry/internal/cell_buffers.hpp"
#include "voroswarm/geometry/internal/clip_polygon.hpp"
#include "voroswarm/geometry/internal/small_sort.hpp"
#include "voroswarm/geometry/internal/team_traversal.hpp"
#include "voroswarm/geometry/limited_cell.hpp"
#include "voroswarm/geometry/spatial_grid.hpp"

namespace voroswarm::geometry {

namespace {


// One agent's candidate neighbours within its cut radius, nearest first once sorted. Each is one
// 64-bit key: the upper half of the distance²'s bits above the grid slot of the point. The bit
// patterns of doubles >= 0 order like their values, so ascending keys are nearest first, and the
// upper half alone is a lower bound of the distance² (its dropped mantissa bits are zeros): the
// security-radius test on it never skips a neighbour that could cut. Distances within 2⁻²⁰ of
// each other may come in grid order, which only changes the rounding of the cell.
class Candidates {
 public:
  /// keys: storage kept from call to call.
  Candidates(const SpatialGrid& grid, std::vector<std::uint64_t>& keys)
      : ids_(grid.indices_in_bucket_order()), points_W_(grid.points_in_bucket_order()), keys_(keys) {}

  void clear() { size_ = 0; }

  /// Keeps the points of one span of the grid closer to p than the cut radius, other than the
  /// agent itself (grid slot `self_slot`). Branch-free (about half the points of a ring qualify,
  /// the worst case for a branch predictor): every point is written, the count advances for those
  /// that qualify.
  void collect(std::span<const std::uint32_t> ids, std::span<const Vec2> points_W, const Vec2& p,
               std::uint64_t self_slot, double cut_sq) {
    if (keys_.size() < size_ + ids.size()) keys_.resize(2 * (size_ + ids.size()));
    const auto first_slot = static_cast<std::uint64_t>(ids.data() - ids_.data());
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const double d_sq = (points_W[k] - p).squaredNorm();
      const std::uint64_t slot = first_slot + k;
      keys_[size_] = (std::bit_cast<std::uint64_t>(d_sq) & kUpperHalf) | slot;
      size_ += static_cast<std::size_t>((d_sq < cut_sq) & (slot != self_slot));
    }
  }

  /// Puts the nearest first: at least the first sorted_count() in order. Past a few candidates,
  /// only those nearer than first_sq are sorted now (gathered at the front without a branch); the
  /// rest wait for sort_rest_within(), which a cell seldom needs when first_sq is chosen well.
  void sort(double first_sq) {
    std::size_t first = size_;
    if (size_ > internal::kSmallSortNetworkMax)
      first = internal::stable_partition_without_branches(
          keys_, size_, [first_sq](std::uint64_t key) { return std::bit_cast<double>(key & kUpperHalf) < first_sq; });
    internal::sort_small(std::span(keys_).first(first));
    sorted_ = first;
  }
  std::size_t sorted_count() const { return sorted_; }
  /// Sorts the rest after the first sorted_count(), keeping only those that may lie within the
  /// cut radius: all later ones are farther than those.
  void sort_rest_within(double cut_sq) {
    const std::size_t kept = internal::keep_without_branches(
        keys_, sorted_, size_, [cut_sq](std::uint64_t key) { return std::bit_cast<double>(key & kUpperHalf) < cut_sq; });
    std::sort(keys_.begin() + static_cast<std::ptrdiff_t>(sorted_), keys_.begin() + static_cast<std::ptrdiff_t>(kept));
    size_ = sorted_ = kept;
  }

  std::size_t size() const { return size_; }
  /// At most the distance² of candidate k (within a relative 2⁻²⁰).
  double distance_sq_lower(std::size_t k) const { return std::bit_cast<double>(keys_[k] & kUpperHalf); }
  std::int32_t id(std::size_t k) const { return static_cast<std::int32_t>(ids_[slot(k)]); }
  const Vec2& point_W(std::size_t k) const { return points_W_[slot(k)]; }

 private:
  static constexpr std::uint64_t kUpperHalf = ~std::uint64_t{0} << 32;
  std::size_t slot(std::size_t k) const { return static_cast<std::uint32_t>(keys_[k]); }

  std::span<const std::uint32_t> ids_;
  std::span<const Vec2> points_W_;
  std::size_t size_ = 0, sorted_ = 0;
  std::vector<std::uint64_t>& keys_;
};

// The buckets that may hold a neighbour whose bisector with p cuts the polygon. Such a neighbour
// is closer than p to some vertex v, so it lies in one of the disks D(v, |v − p|); this is the
// bounding box of their union, widened by the clipping's tolerance. For a cell that reaches far
// out on one side (an agent at the edge of its team) it is far smaller than the disk of the cut
// radius, which is centred on the agent and takes in the team behind it.
SpatialGrid::Block flower_block(const SpatialGrid& grid, std::span<const Vec2> vertices_W, const Vec2& p_W, double tolerance_m) {
  Vec2 lo = p_W, hi = p_W;
  for (const Vec2& v : vertices_W) {
    const double reach_m = (v - p_W).norm() * (1.0 + 1e-9) + tolerance_m;
    lo = lo.cwiseMin(v - Vec2::Constant(reach_m));
    hi = hi.cwiseMax(v + Vec2::Constant(reach_m));
  }
  return grid.block_of(lo, hi);
}

// Agents at bucket-order positions [from, to): each one's cell into cell_for(i, buffers), then
// done(i, buffers); upcoming(j) comes kBatch to 2·kBatch − 1 visits before cell_for(j) (the
// first kBatch agents of the range before any visit), for the caller to prefetch what it writes.
template <class CellFor, class Done, class Upcoming>
void cells_in_range(const ConvexPolygon& domain, const SpatialGrid& grid, double range_m, std::size_t from,
                    std::size_t to, CellWorkspace::Buffers& buffers, CellFor&& cell_for, Done&& done, Upcoming&& upcoming) {
  const double reach_sq = std::isfinite(range_m) ? 4.0 * range_m * range_m : std::numeric_limits<double>::infinity();
  const double h = grid.bucket_size();
  const double first_share_sq = internal::kNearestSortedFirst * h * h / std::numbers::pi;
  internal::ClipPolygon& polygon = buffers.polygon;
  Candidates candidates(grid, buffers.candidate_keys);
  const std::span<const std::uint32_t> order = grid.indices_in_bucket_order();
  auto announce = [&](std::size_t at) {
    for (std::size_t k = at; k < std::min(at + internal::kAnnounceBatch, to); ++k) upcoming(order[k]);
  };
  announce(from);
  std::size_t position = from;  // of the agent being visited in bucket order: its slot in the grid
  grid.for_each_in_bucket_order(from, to, [&](std::uint32_t i, const Vec2& p, std::int64_t column, std::int64_t row) {
    if ((position - from) % internal::kAnnounceBatch == 0) announce(position + internal::kAnnounceBatch);
    const auto self = static_cast<std::int32_t>(i);
    const double tolerance = geometric_tolerance(domain, p);
    polygon.reset(domain, p, tolerance);
    double cut_sq = polygon.cut_radius_sq(reach_sq);
    SpatialGrid::Block may_cut{};  // the buckets that may hold a point that cuts the polygon
    // Rings 0 and 1 together (one span per row of their 3×3 block), then one ring at a time until
    // the next ring is out of reach.
    for (std::int64_t ring = 0; !polygon.empty(); ++ring) {
      candidates.clear();
      auto collect = [&](std::span<const std::uint32_t> ids, std::span<const Vec2> points_W) {
        candidates.collect(ids, points_W, p, position, cut_sq);
      };
      if (ring == 0) {
        grid.for_each_row_of_block(column, row, ++ring, collect);
      } else {
        grid.for_each_bucket_in_ring_within(column, row, ring, may_cut, collect);
      }
      // A first share of about kNearestSortedFirst candidates, were they spread evenly over the
      // block of rings 0 and 1 (an unlimited cell's block holds 40–50).
      candidates.sort(ring == 1 ? first_share_sq * 9.0 / static_cast<double>(std::max<std::size_t>(candidates.size(), 1))
                                : std::numeric_limits<double>::infinity());
      for (std::size_t k = 0; k < candidates.size(); ++k) {
        if (k == candidates.sorted_count()) candidates.sort_rest_within(cut_sq);
        if (k == candidates.size() || candidates.distance_sq_lower(k) >= cut_sq) break;
        if (!polygon.clip_bisector(self, p, candidates.id(k), candidates.point_W(k))) break;
        cut_sq = polygon.cut_radius_sq(reach_sq);
      }
      const double next_ring_distance = static_cast<double>(ring) * h;
      if (next_ring_distance * next_ring_distance >= cut_sq || grid.ring_outside(column, row, ring + 1)) break;
      may_cut = flower_block(grid, polygon.vertices(), p, tolerance);
      if (SpatialGrid::ring_encloses(column, row, ring + 1, may_cut)) break;
    }
    polygon.write_cell(p, range_m, cell_for(i, buffers));
    done(i, buffers);
    ++position;
  });
}

// Agents per chunk of shared-out work: enough that a chunk's set-up (a bucket search) is noise,
// few enough that two threads finish together.
constexpr std::size_t kAgentsPerChunk = 512;

// The scratch of worker w: the workspace's own for the caller, one more per pool thread.
CellWorkspace::Buffers& worker_buffers(TeamCellsWorkspace& workspace, std::size_t worker) {
  if (worker == 0) return workspace.cell.buffers();
  return workspace.workers[worker - 1].buffers();
}

// Which worker meets which cell is chance, and each grows its scratch to the largest it met: after
// a shared-out pass every worker gets the room the largest needed, so that passes over the same
// team allocate nothing from the second on.
void share_room(TeamCellsWorkspace& workspace, std::size_t workers) {
  if (workers < 2) return;
  CellWorkspace::Buffers& first = workspace.cell.buffers();
  for (std::size_t w = 1; w < workers; ++w) first.make_room_like(worker_buffers(workspace, w));
  for (std::size_t w = 1; w < workers; ++w) worker_buffers(workspace, w).make_room_like(first);
}

// Every agent's cell, shared out over the pool's threads in chunks of the grid's bucket order.
template <class CellFor, class Done, class Upcoming>
void team_cells(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                TeamCellsWorkspace& workspace, parallel::ThreadPool* pool, CellFor&& cell_for, Done&& done,
                Upcoming&& upcoming) {
  if (positions_W.empty()) return;
  // Rings 0 and 1 hold every neighbour that can matter once the bucket is at least the cut radius
  // (at most 2r; typically about 1.5× the default bucket, twice a cell's reach). Buckets of
  // min(2r, 1.5× default), never below the default, so most agents need no second ring.
  const double default_m = SpatialGrid::default_bucket_size(positions_W);
  const double bucket_m = std::max(default_m, std::min(2.0 * range_m, 1.5 * default_m));
  workspace.grid.rebuild(positions_W, bucket_m);
  const std::size_t workers = parallel::workers_of(pool);
  if (workspace.workers.size() + 1 < workers) workspace.workers.resize(workers - 1);
  parallel::for_each_chunk(pool, positions_W.size(), kAgentsPerChunk, [&](std::size_t from, std::size_t to, std::size_t worker) {
    cells_in_range(domain, workspace.grid, range_m, from, to, worker_buffers(workspace, worker), cell_for, done, upcoming);
  });
  share_room(workspace, workers);
}

}  // namespace

namespace internal {

void for_each_team_cell_announcing(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                                   TeamCellsWorkspace& workspace, const std::function<void(std::size_t, const Cell&)>& visit,
                                   const std::function<void(std::size_t)>& upcoming) {
  team_cells(domain, positions_W, range_m, workspace, nullptr,
             [](std::size_t, CellWorkspace::Buffers& b) -> Cell& { return b.cell; },
             [&](std::size_t i, CellWorkspace::Buffers& b) { visit(i, b.cell); }, upcoming);
}

}  // namespace internal

void build_team_cells(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                      std::vector<Cell>& cells) {
  TeamCellsWorkspace workspace;
  build_team_cells(domain, positions_W, range_m, workspace, cells);
}

void build_team_cells(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                      TeamCellsWorkspace& workspace, std::vector<Cell>& cells, parallel::ThreadPool* pool) {
  cells.resize(positions_W.size());
  team_cells(domain, positions_W, range_m, workspace, pool,
             [&](std::size_t i, CellWorkspace::Buffers&) -> Cell& { return cells[i]; },
             [](std::size_t, CellWorkspace::Buffers&) {}, [&](std::size_t j) { __builtin_prefetch(&cells[j], 1); });
}

void limit_to_range(const ConvexPolygon& domain, std::span<const Cell> unlimited, double range_m,
                    TeamCellsWorkspace& workspace, std::vector<Cell>& limited, parallel::ThreadPool* pool) {
  limited.resize(unlimited.size());
  const std::size_t workers = parallel::workers_of(pool);
  if (workspace.workers.size() + 1 < workers) workspace.workers.resize(workers - 1);
  parallel::for_each_chunk(pool, unlimited.size(), kAgentsPerChunk, [&](std::size_t from, std::size_t to, std::size_t worker) {
    internal::ClipPolygon& polygon = worker_buffers(workspace, worker).polygon;
    for (std::size_t i = from; i < to; ++i) {
      const Vec2& p = unlimited[i].center_W;
      polygon.load(unlimited[i], geometric_tolerance(domain, p));
      polygon.write_cell(p, range_m, limited[i]);
    }
  });
  share_room(workspace, workers);
}

void for_each_team_cell(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                        const std::function<void(std::size_t, const Cell&)>& visit) {
  TeamCellsWorkspace workspace;
  for_each_team_cell(domain, positions_W, range_m, workspace, visit);
}

void for_each_team_cell(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                        TeamCellsWorkspace& workspace, const std::function<void(std::size_t, const Cell&)>& visit) {
  team_cells(domain, positions_W, range_m, workspace, nullptr,
             [](std::size_t, CellWorkspace::Buffers& b) -> Cell& { return b.cell; },
             [&](std::size_t i, CellWorkspace::Buffers& b) { visit(i, b.cell); }, [](std::size_t) {});
}

void for_each_team_cell(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                        TeamCellsWorkspace& workspace, const std::function<void(std::size_t, const Cell&)>& visit,
                        PerAgentResults results, parallel::ThreadPool* pool) {
  auto* const base = static_cast<char*>(results.data);
  team_cells(domain, positions_W, range_m, workspace, pool,
             [](std::size_t, CellWorkspace::Buffers& b) -> Cell& { return b.cell; },
             [&](std::size_t i, CellWorkspace::Buffers& b) { visit(i, b.cell); },
             [&](std::size_t j) { __builtin_prefetch(base + j * results.stride_bytes, 1); });
}

}  // namespace voroswarm::geometry
