#pragma once
// A Hilbert curve through a box: an order of points in which neighbours along the order are
// neighbours in the plane. Numbering a team along it keeps the state of drones that hear each
// other near in memory.
#include <cstdint>
#include <span>
#include <vector>

#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::geometry {

/// The cell (x, y) of the 2^bits × 2^bits grid as its position along the Hilbert curve that
/// starts at (0, 0) and ends at (2^bits − 1, 0); x, y < 2^bits, 1 <= bits <= 31.
std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y, int bits);

/// The indices of the points in the order of the Hilbert curve through their bounding box, on a
/// grid of 2^16 cells a side; points in one cell keep their order. Points must be finite.
std::vector<std::uint32_t> hilbert_order(std::span<const Vec2> points_W);

}  // namespace voroswarm::geometry
