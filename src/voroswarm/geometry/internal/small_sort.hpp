#pragma once
// Sorting the few candidate neighbours of one cell (typically 4–16) with Batcher's odd–even merge
// network, pruned to their exact count: a fixed sequence of branch-free compare-exchanges, where
// insertion sort mispredicts a branch per element on these random keys. Longer lists fall back
// to std::sort.
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <span>
#include <utility>

namespace voroswarm::geometry::internal {

namespace detail {

// Comparators of Batcher's network on N = 2^k inputs (Knuth, TAOCP 5.3.4, algorithm M).
template <int N>
constexpr auto batcher_network() {
  std::array<std::pair<int, int>, N * N> pairs{};
  int count = 0;
  for (int p = 1; p < N; p *= 2)
    for (int k = p; k >= 1; k /= 2)
      for (int j = k % p; j + k < N; j += 2 * k)
        for (int i = 0; i < std::min(k, N - j - k); ++i)
          if ((i + j) / (2 * p) == (i + j + k) / (2 * p)) pairs[count++] = {i + j, i + j + k};
  return std::pair{pairs, count};
}

// Batcher's network on the next power of two, keeping the comparators among the first N wires:
// the others would only meet the +∞ padding, which never moves (a comparator puts the larger key
// on its higher wire), so these sort N keys in place.
template <int N>
constexpr auto pruned_network() {
  constexpr int kWires = std::bit_ceil(static_cast<unsigned>(N));
  constexpr auto kFull = batcher_network<kWires>();
  std::array<std::pair<int, int>, kFull.second> pairs{};
  int count = 0;
  for (int c = 0; c < kFull.second; ++c)
    if (kFull.first[c].second < N) pairs[count++] = kFull.first[c];
  return std::pair{pairs, count};
}

template <int N>
void sort_network(std::span<std::uint64_t> keys) {
  static constexpr auto kNetwork = pruned_network<N>();
  std::uint64_t* key = keys.data();
#pragma GCC unroll 64
  for (int c = 0; c < kNetwork.second; ++c) {
    std::uint64_t& a = key[kNetwork.first[c].first];
    std::uint64_t& b = key[kNetwork.first[c].second];
    const std::uint64_t low = a < b ? a : b, high = a < b ? b : a;
    a = low;
    b = high;
  }
}

template <int... Ns>
void sort_network_of_size(std::span<std::uint64_t> keys, std::integer_sequence<int, Ns...>) {
  ((keys.size() == static_cast<std::size_t>(Ns) ? sort_network<Ns>(keys) : void()), ...);
}

}  // namespace detail

/// Sorts keys ascending.
inline void sort_small(std::span<std::uint64_t> keys) {
  if (keys.size() <= 1) return;
  if (keys.size() > 16) return std::sort(keys.begin(), keys.end());
  detail::sort_network_of_size(keys, std::integer_sequence<int, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16>());
}

}  // namespace voroswarm::geometry::internal
