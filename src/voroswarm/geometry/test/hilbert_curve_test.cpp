#include "voroswarm/geometry/hilbert_curve.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

namespace voroswarm::geometry {
namespace {

// The defining properties, cell by cell: every cell of the grid has its own place on the curve,
// the curve runs from (0, 0) to (side − 1, 0), and each step moves to an edge neighbour.
TEST(HilbertCurve, VisitsEveryCellOnceStepByStepToANeighbour) {
  for (int bits = 1; bits <= 6; ++bits) {
    const std::uint32_t side = std::uint32_t{1} << bits;
    std::vector<int> x_at(side * side, -1), y_at(side * side, -1);
    for (std::uint32_t x = 0; x < side; ++x)
      for (std::uint32_t y = 0; y < side; ++y) {
        const std::uint64_t d = hilbert_index(x, y, bits);
        ASSERT_LT(d, std::uint64_t{side} * side) << bits;
        ASSERT_EQ(x_at[d], -1) << "two cells at " << d;
        x_at[d] = static_cast<int>(x), y_at[d] = static_cast<int>(y);
      }
    EXPECT_EQ(x_at.front(), 0);
    EXPECT_EQ(y_at.front(), 0);
    EXPECT_EQ(x_at.back(), static_cast<int>(side) - 1);
    EXPECT_EQ(y_at.back(), 0);
    for (std::size_t d = 1; d < x_at.size(); ++d)
      ASSERT_EQ(std::abs(x_at[d] - x_at[d - 1]) + std::abs(y_at[d] - y_at[d - 1]), 1) << "bits " << bits << " step " << d;
  }
}

// The points of a shuffled 16 × 16 lattice come out in the curve's order of their cells.
TEST(HilbertCurve, OrdersPointsAlongTheCurve) {
  std::vector<Vec2> points;
  for (int x = 0; x < 16; ++x)
    for (int y = 0; y < 16; ++y) points.emplace_back(10.0 + 3.0 * x, -5.0 + 2.0 * y);
  std::shuffle(points.begin(), points.end(), std::mt19937(4));
  const std::vector<std::uint32_t> order = hilbert_order(points);
  ASSERT_EQ(order.size(), points.size());
  for (std::size_t k = 1; k < order.size(); ++k) {
    const Vec2 step = points[order[k]] - points[order[k - 1]];
    EXPECT_DOUBLE_EQ(std::abs(step.x()) / 3.0 + std::abs(step.y()) / 2.0, 1.0) << k;
  }
  EXPECT_EQ(points[order.front()], Vec2(10.0, -5.0));
  EXPECT_EQ(points[order.back()], Vec2(55.0, -5.0));
}

TEST(HilbertCurve, CoincidentPointsKeepTheirOrder) {
  const std::vector<Vec2> same(5, Vec2(1.0, 2.0));
  EXPECT_EQ(hilbert_order(same), (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
  const std::vector<Vec2> on_a_line{{3.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}, {1.0, 0.0}};
  EXPECT_EQ(hilbert_order(on_a_line), (std::vector<std::uint32_t>{1, 3, 2, 0}));
  EXPECT_TRUE(hilbert_order({}).empty());
}

}  // namespace
}  // namespace voroswarm::geometry
