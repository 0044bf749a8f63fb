#include "voroswarm/geometry/internal/small_sort.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace voroswarm::internal {
namespace {

// Every length through the network sizes and past them, keys with and without repeats, against
// std::sort.
TEST(SmallSort, AgreesWithStdSortAtEveryLength) {
  std::mt19937_64 rng(3);
  for (std::size_t length = 0; length <= 40; ++length) {
    for (const std::uint64_t spread : {std::uint64_t{3}, ~std::uint64_t{0}}) {
      for (int trial = 0; trial < 50; ++trial) {
        std::vector<std::uint64_t> keys(length);
        for (std::uint64_t& key : keys) key = rng() % spread;
        std::vector<std::uint64_t> expected = keys;
        std::sort(expected.begin(), expected.end());
        sort_small(keys);
        ASSERT_TRUE(keys == expected) << "length " << length << " spread " << spread;
      }
    }
  }
}

}  // namespace
}  // namespace voroswarm::internal
