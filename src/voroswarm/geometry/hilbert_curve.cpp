#include "voroswarm/geometry/hilbert_curve.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace voroswarm::geometry {

// From the coarsest level down: the quadrant gives two digits of the index, and the cell is
// turned into the quadrant's own frame, where the curve again runs from (0, 0) to (side − 1, 0).
std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, int bits) {
  std::uint64_t index = 0;
  for (std::uint32_t half = std::uint32_t{1} << (bits - 1); half > 0; half >>= 1) {
    const std::uint32_t right = (x & half) != 0 ? 1 : 0, top = (y & half) != 0 ? 1 : 0;
    index += std::uint64_t{half} * half * ((3 * right) ^ top);
    if (top == 0) {  // the lower quadrants are the curve of the half side, transposed (and mirrored on the right)
      if (right == 1) x = half - 1 - (x & (half - 1)), y = half - 1 - (y & (half - 1));
      std::swap(x, y);
    }
    x &= half - 1, y &= half - 1;
  }
  return index;
}

std::vector<std::uint32_t> hilbert_order(std::span<const Vec2> points_W) {
  if (points_W.empty()) return {};
  constexpr int kBits = 16;
  constexpr double kLastCell = (1 << kBits) - 1;
  Vec2 lo = points_W[0], hi = points_W[0];
  for (const Vec2& p : points_W) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Vec2 scale = (hi - lo).cwiseMax(Vec2::Constant(1e-300)).cwiseInverse() * kLastCell;
  auto cell = [&](double offset, double per_m) { return static_cast<std::uint32_t>(std::clamp(offset * per_m, 0.0, kLastCell)); };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(points_W.size());
  for (std::uint32_t k = 0; k < points_W.size(); ++k) {
    const Vec2 d = points_W[k] - lo;
    keyed[k] = {hilbert_index(cell(d.x(), scale.x()), cell(d.y(), scale.y()), kBits), k};
  }
  std::sort(keyed.begin(), keyed.end());  // by key, then by index
  std::vector<std::uint32_t> order(keyed.size());
  for (std::size_t k = 0; k < keyed.size(); ++k) order[k] = keyed[k].second;
  return order;
}

}  // namespace voroswarm::geometry
