#pragma once
// Uniform bucket grid over a point set (flat CSR arrays), for neighbour queries in rings of
// buckets around a point. Building is O(n); a ring query touches only the buckets of that ring.
// The grid keeps its own copy of the points in bucket order, so a query reads contiguous memory
// instead of chasing indices into the caller's array.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::geometry {

class SpatialGrid {
 public:
  /// Buckets of side about bucket_size_m, at most ~4n buckets in all.
  SpatialGrid(std::span<const Vec2> points_W, double bucket_size_m) { rebuild(points_W, bucket_size_m); }
  /// An empty grid, to rebuild() later.
  SpatialGrid() = default;

  /// The grid of a new point set, in the storage of the old one: a caller that rebuilds every step
  /// allocates (and the kernel maps and zeroes) nothing after the first.
  /// Throws std::invalid_argument if a point is not finite.
  void rebuild(std::span<const Vec2> points_W, double bucket_size_m);

  /// Bucket side chosen for about two points per bucket.
  static double default_bucket_size(std::span<const Vec2> points_W);

  double bucket_size() const { return bucket_m_; }
  std::int64_t columns() const { return columns_; }
  std::int64_t rows() const { return rows_; }
  std::int64_t column_of(const Vec2& q_W) const;
  std::int64_t row_of(const Vec2& q_W) const;
  std::size_t bucket_of(const Vec2& q_W) const { return static_cast<std::size_t>(row_of(q_W) * columns_ + column_of(q_W)); }

  /// Calls visit(indices, points) with the contents of each bucket at Chebyshev distance exactly
  /// `ring` from bucket (column, row): two spans of equal length. Every point in ring k lies at
  /// least (k − 1)·bucket_size() away from any point of the centre bucket.
  template <class Visit>
  void for_each_bucket_in_ring(std::int64_t column, std::int64_t row, std::int64_t ring, Visit&& visit) const {
    for_each_bucket_in_ring_within(column, row, ring, Block{0, columns_ - 1, 0, rows_ - 1}, visit);
  }

  /// A block of buckets: columns [column_lo, column_hi] × rows [row_lo, row_hi].
  struct Block {
    std::int64_t column_lo, column_hi, row_lo, row_hi;
  };
  /// The buckets that hold the points of the box [lo, hi], clamped to the grid.
  Block block_of(const Vec2& lo_W, const Vec2& hi_W) const { return {column_of(lo_W), column_of(hi_W), row_of(lo_W), row_of(hi_W)}; }
  /// Whether ring `ring` around bucket (column, row), and every ring beyond it, misses a block
  /// that holds that bucket: the ring's square then encloses the block.
  static bool ring_encloses(std::int64_t column, std::int64_t row, std::int64_t ring, const Block& b) {
    return column - ring < b.column_lo && column + ring > b.column_hi && row - ring < b.row_lo && row + ring > b.row_hi;
  }
  /// for_each_bucket_in_ring restricted to the buckets of `block`, in the same order.
  template <class Visit>
  void for_each_bucket_in_ring_within(std::int64_t column, std::int64_t row, std::int64_t ring, const Block& block,
                                      Visit&& visit) const {
    auto bucket = [&](std::int64_t c, std::int64_t r) {
      const auto b = static_cast<std::size_t>(r * columns_ + c);
      const std::size_t begin = start_[b], size = start_[b + 1] - begin;
      visit(std::span<const std::uint32_t>(index_.data() + begin, size), std::span<const Vec2>(points_W_.data() + begin, size));
    };
    const std::int64_t last_row = std::min(row + ring, block.row_hi);
    for (std::int64_t r = std::max(row - ring, block.row_lo); r <= last_row; ++r) {
      if (r == row - ring || r == row + ring) {
        const std::int64_t last_column = std::min(column + ring, block.column_hi);
        for (std::int64_t c = std::max(column - ring, block.column_lo); c <= last_column; ++c) bucket(c, r);
      } else {
        const auto in_block = [&](std::int64_t c) { return c >= block.column_lo && c <= block.column_hi; };
        if (in_block(column - ring)) bucket(column - ring, r);
        if (in_block(column + ring)) bucket(column + ring, r);
      }
    }
  }

  /// Calls visit(indices, points) once per row of the block of buckets within Chebyshev distance
  /// `half_width` of bucket (column, row): rings 0 … half_width in as few spans as the CSR order
  /// allows (a row of the block is contiguous), so short per-bucket loops are not paid for.
  template <class Visit>
  void for_each_row_of_block(std::int64_t column, std::int64_t row, std::int64_t half_width, Visit&& visit) const {
    const auto first_column = static_cast<std::size_t>(std::max<std::int64_t>(column - half_width, 0));
    const auto last_column = static_cast<std::size_t>(std::min<std::int64_t>(column + half_width, columns_ - 1));
    const std::int64_t last_row = std::min<std::int64_t>(row + half_width, rows_ - 1);
    for (std::int64_t r = std::max<std::int64_t>(row - half_width, 0); r <= last_row; ++r) {
      const auto row_start = static_cast<std::size_t>(r * columns_);
      const std::size_t begin = start_[row_start + first_column], size = start_[row_start + last_column + 1] - begin;
      visit(std::span<const std::uint32_t>(index_.data() + begin, size),
            std::span<const Vec2>(points_W_.data() + begin, size));
    }
  }

  /// The same, one point at a time: visit(index, point).
  template <class Visit>
  void for_each_in_ring(std::int64_t column, std::int64_t row, std::int64_t ring, Visit&& visit) const {
    for_each_bucket_in_ring(column, row, ring, [&](std::span<const std::uint32_t> indices, std::span<const Vec2> points) {
      for (std::size_t k = 0; k < indices.size(); ++k) visit(indices[k], points[k]);
    });
  }

  /// Calls visit(index, point, column, row) for every point, bucket by bucket in row-major order:
  /// consecutive points are neighbours in space, so per-point ring queries stay in cache.
  template <class Visit>
  void for_each_in_bucket_order(Visit&& visit) const {
    for (std::int64_t r = 0; r < rows_; ++r)
      for (std::int64_t c = 0; c < columns_; ++c) {
        const auto bucket = static_cast<std::size_t>(r * columns_ + c);
        for (std::uint32_t k = start_[bucket]; k < start_[bucket + 1]; ++k) visit(index_[k], points_W_[k], c, r);
      }
  }

  /// The same for the points at positions [from, to) of that order (a share of the work).
  template <class Visit>
  void for_each_in_bucket_order(std::size_t from, std::size_t to, Visit&& visit) const {
    if (from >= to) return;
    // The bucket holding position `from`: the last one that starts at or before it.
    auto bucket = static_cast<std::size_t>(std::upper_bound(start_.begin(), start_.end(), from) - start_.begin()) - 1;
    for (std::size_t k = from; k < to; ++k) {
      while (start_[bucket + 1] <= k) ++bucket;
      const auto b = static_cast<std::int64_t>(bucket);
      visit(index_[k], points_W_[k], b % columns_, b / columns_);
    }
  }

  /// The point indices in the order for_each_in_bucket_order visits them.
  std::span<const std::uint32_t> indices_in_bucket_order() const { return index_; }
  /// The points in that order (the spans handed to visitors are pieces of it).
  std::span<const Vec2> points_in_bucket_order() const { return points_W_; }

  /// True when ring `ring` around (column, row) lies wholly outside the grid.
  bool ring_outside(std::int64_t column, std::int64_t row, std::int64_t ring) const {
    return column - ring < 0 && column + ring >= columns_ && row - ring < 0 && row + ring >= rows_;
  }

 private:
  Vec2 origin_W_ = Vec2::Zero();
  double bucket_m_ = 1.0;
  std::int64_t columns_ = 1, rows_ = 1;
  std::vector<std::uint32_t> start_;  // bucket b holds index_[start_[b] .. start_[b+1])
  std::vector<std::uint32_t> index_;
  std::vector<Vec2> points_W_;  // points_W_[k] = the caller's point index_[k]
  std::vector<std::uint32_t> bucket_;  // scratch of rebuild(): the bucket of each caller's point
};

}  // namespace voroswarm::geometry
