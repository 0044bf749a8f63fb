#include "voroswarm/geometry/spatial_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace voroswarm::geometry {
namespace {

struct Box {
  Vec2 lo, hi;
};

Box bounds(std::span<const Vec2> points_W) {
  Box box{Vec2::Zero(), Vec2::Zero()};
  if (points_W.empty()) return box;
  box.lo = box.hi = points_W[0];
  for (const Vec2& p : points_W) {
    box.lo = box.lo.cwiseMin(p);
    box.hi = box.hi.cwiseMax(p);
  }
  return box;
}

}  // namespace

double SpatialGrid::default_bucket_size(std::span<const Vec2> points_W) {
  const Box box = bounds(points_W);
  const Vec2 size = (box.hi - box.lo).cwiseMax(1e-9);
  const double n = static_cast<double>(std::max<std::size_t>(points_W.size(), 1));
  return std::sqrt(2.0 * size.x() * size.y() / n);
}

void SpatialGrid::rebuild(std::span<const Vec2> points_W, double bucket_size_m) {
  const Box box = bounds(points_W);
  // A NaN compares false and drops out of min/max; the sum catches it, and infinities too.
  if (!(box.lo.allFinite() && box.hi.allFinite()) ||
      !std::isfinite(std::accumulate(points_W.begin(), points_W.end(), 0.0, [](double a, const Vec2& p) { return a + p.x() + p.y(); })))
    throw std::invalid_argument("spatial grid: a point is not finite");
  origin_W_ = box.lo;
  const Vec2 size = box.hi - box.lo;
  // Never more than ~4n buckets, whatever the caller asks for.
  const double n = static_cast<double>(std::max<std::size_t>(points_W.size(), 1));
  const double floor_m = std::sqrt(size.x() * size.y() / (4.0 * n));
  bucket_m_ = std::max({bucket_size_m, floor_m, size.maxCoeff() / (4.0 * n), 1e-9});
  columns_ = static_cast<std::int64_t>(size.x() / bucket_m_) + 1;
  rows_ = static_cast<std::int64_t>(size.y() / bucket_m_) + 1;

  // Counting sort by bucket, stable. start_[b] serves as the write cursor of bucket b, which leaves
  // it at the start of bucket b + 1; one shift puts it back.
  start_.assign(static_cast<std::size_t>(columns_ * rows_) + 1, 0);
  bucket_.resize(points_W.size());
  for (std::size_t k = 0; k < points_W.size(); ++k) {
    bucket_[k] = static_cast<std::uint32_t>(bucket_of(points_W[k]));
    ++start_[bucket_[k] + 1];
  }
  std::partial_sum(start_.begin(), start_.end(), start_.begin());
  index_.resize(points_W.size());
  points_W_.resize(points_W.size());
  for (std::size_t k = 0; k < points_W.size(); ++k) {
    const std::uint32_t slot = start_[bucket_[k]]++;
    index_[slot] = static_cast<std::uint32_t>(k);
    points_W_[slot] = points_W[k];
  }
  std::shift_right(start_.begin(), start_.end(), 1);
  start_[0] = 0;
}

namespace {

// floor(offset / bucket) clamped to [0, count − 1] before it becomes an integer (a far or NaN
// query point must not overflow the cast).
std::int64_t clamped_index(double offset_m, double bucket_m, std::int64_t count) {
  const double k = std::floor(offset_m / bucket_m);
  if (!(k > 0.0)) return 0;
  return k >= static_cast<double>(count - 1) ? count - 1 : static_cast<std::int64_t>(k);
}

}  // namespace

std::int64_t SpatialGrid::column_of(const Vec2& q_W) const { return clamped_index(q_W.x() - origin_W_.x(), bucket_m_, columns_); }

std::int64_t SpatialGrid::row_of(const Vec2& q_W) const { return clamped_index(q_W.y() - origin_W_.y(), bucket_m_, rows_); }

}  // namespace voroswarm::geometry
