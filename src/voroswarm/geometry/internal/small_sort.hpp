#pragma once
// Sorting the few candidate neighbours of one cell (typically 4–16) with Batcher's odd–even merge
// network, pruned to their exact count: a fixed sequence of compare-exchanges without branches, where
// insertion sort mispredicts a branch per element on these random keys. Longer lists fall back
// to std::sort.
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <functional>
#include <span>
#include <utility>
#include <vector>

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

template <int N, class T, class Less>
void sort_network(std::span<T> keys, Less less) {
  static constexpr auto kNetwork = pruned_network<N>();
  T* key = keys.data();
#pragma GCC unroll 64
  for (int c = 0; c < kNetwork.second; ++c) {
    T& a = key[kNetwork.first[c].first];
    T& b = key[kNetwork.first[c].second];
    const bool swap = less(b, a);
    const T low = swap ? b : a, high = swap ? a : b;
    a = low;
    b = high;
  }
}

template <class T, class Less, int... Ns>
void sort_network_of_size(std::span<T> keys, Less less, std::integer_sequence<int, Ns...>) {
  ((keys.size() == static_cast<std::size_t>(Ns) ? sort_network<Ns>(keys, less) : void()), ...);
}

}  // namespace detail

/// The longest list sort_small() sorts by a network.
inline constexpr std::size_t kSmallSortNetworkMax = 16;

/// Sorts keys ascending by less (a strict weak order; elements it finds equivalent may come in any
/// order).
template <class T, class Less>
void sort_small(std::span<T> keys, Less less) {
  if (keys.size() <= 1) return;
  if (keys.size() > kSmallSortNetworkMax) return std::sort(keys.begin(), keys.end(), less);
  detail::sort_network_of_size(keys, less, std::integer_sequence<int, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16>());
}

/// Moves the first `size` items for which is_nearer holds to the front, in their order, the
/// others after them, in theirs; returns how many hold. Every item is written both ways and the
/// two counts advanced by the test, so nothing waits on a branch or on a store just made; the
/// vector's tail beyond `size` is the scratch (grown to 2·size if shorter).
template <class T, class Pred>
std::size_t stable_partition_without_branches(std::vector<T>& items, std::size_t size, Pred is_nearer) {
  if (items.size() < 2 * size) items.resize(2 * size);
  T* const nearer = items.data() + size;
  std::size_t near_count = 0, far_count = 0;
  for (std::size_t k = 0; k < size; ++k) {
    const T item = items[k];
    const bool near = is_nearer(item);
    nearer[near_count] = item;
    items[far_count] = item;
    near_count += static_cast<std::size_t>(near);
    far_count += static_cast<std::size_t>(!near);
  }
  std::copy_backward(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(far_count),
                     items.begin() + static_cast<std::ptrdiff_t>(size));
  std::copy(nearer, nearer + near_count, items.begin());
  return near_count;
}

/// Keeps, in order, the items of [from, to) for which keep holds, at from onwards; returns where
/// they end. Without a branch: each item is written, the count advanced by the test.
template <class T, class Pred>
std::size_t keep_without_branches(std::vector<T>& items, std::size_t from, std::size_t to, Pred keep) {
  std::size_t kept = from;
  for (std::size_t k = from; k < to; ++k) {
    const T item = items[k];
    items[kept] = item;
    kept += static_cast<std::size_t>(keep(item));
  }
  return kept;
}

/// How many of a cell's nearest candidates the builders sort first, when there are more than a
/// network sorts: the cut radius of a cell seldom reaches further than about a dozen neighbours.
inline constexpr double kNearestSortedFirst = 12.0;

/// Sorts keys ascending.
inline void sort_small(std::span<std::uint64_t> keys) { sort_small(keys, std::less<>()); }

}  // namespace voroswarm::geometry::internal
