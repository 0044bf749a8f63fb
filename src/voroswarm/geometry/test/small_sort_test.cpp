#include "voroswarm/geometry/internal/small_sort.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <random>
#include <vector>

namespace voroswarm::geometry::internal {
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

// By the 0–1 principle (Knuth, TAOCP 5.3.4) a comparator network sorts every input once it sorts
// every input of zeros and ones: all 2^n of them for each network size n.
TEST(SmallSort, EachNetworkSortsEveryZeroOneInput) {
  for (std::size_t n = 2; n <= 16; ++n) {
    for (std::uint32_t bits = 0; bits < (1u << n); ++bits) {
      std::vector<std::uint64_t> keys(n);
      for (std::size_t k = 0; k < n; ++k) keys[k] = (bits >> k) & 1u;
      sort_small(keys);
      ASSERT_TRUE(std::is_sorted(keys.begin(), keys.end())) << "size " << n << " input " << bits;
      ASSERT_EQ(std::count(keys.begin(), keys.end(), 1u), std::popcount(bits)) << "size " << n << " input " << bits;
    }
  }
}

}  // namespace
}  // namespace voroswarm::geometry::internal
