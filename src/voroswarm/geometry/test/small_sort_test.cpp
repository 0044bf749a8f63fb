#include "voroswarm/geometry/internal/small_sort.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <random>
#include <utility>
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

// (distance², index) pairs in the lexicographic order the cell builder uses, with equal distances,
// against std::sort.
TEST(SmallSort, SortsPairsByAGivenOrder) {
  std::mt19937_64 rng(5);
  const auto less = [](const std::pair<double, std::uint32_t>& a, const std::pair<double, std::uint32_t>& b) {
    return a.first < b.first || (a.first == b.first && a.second < b.second);
  };
  for (std::size_t length = 0; length <= 24; ++length) {
    for (int trial = 0; trial < 50; ++trial) {
      std::vector<std::pair<double, std::uint32_t>> items(length);
      for (std::uint32_t k = 0; k < length; ++k) items[k] = {static_cast<double>(rng() % 5), k};
      std::shuffle(items.begin(), items.end(), rng);
      std::vector<std::pair<double, std::uint32_t>> expected = items;
      std::sort(expected.begin(), expected.end());
      sort_small(std::span(items), less);
      ASSERT_TRUE(items == expected) << "length " << length;
    }
  }
}

// Against std::stable_partition: the same items in the same order, the same count, for every
// share from none to all.
TEST(SmallSort, PartitionsWithoutBranchesAsStablePartitionDoes) {
  std::mt19937_64 rng(8);
  for (std::size_t length = 0; length <= 60; length += 3) {
    for (const std::uint64_t limit : {std::uint64_t{0}, std::uint64_t{30}, std::uint64_t{70}, std::uint64_t{101}}) {
      std::vector<std::uint64_t> items(length);
      for (std::uint64_t& item : items) item = rng() % 100;
      std::vector<std::uint64_t> expected = items;
      const auto below = [limit](std::uint64_t item) { return item < limit; };
      const auto expected_count = static_cast<std::size_t>(std::stable_partition(expected.begin(), expected.end(), below) - expected.begin());
      ASSERT_EQ(stable_partition_without_branches(items, length, below), expected_count);
      ASSERT_TRUE(std::equal(expected.begin(), expected.end(), items.begin())) << "length " << length << " limit " << limit;
    }
  }
}

}  // namespace
}  // namespace voroswarm::geometry::internal
