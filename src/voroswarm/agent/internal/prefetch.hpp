#pragma once
// Asks for every cache line of an array at once, ahead of a pass over it: a drone's arrays are
// small (a kilobyte or two) and cold when a large team's round comes back to it, too short for
// the hardware prefetcher to pick up, so the misses would otherwise come one after another.
#include <cstddef>
#include <span>

namespace voroswarm::agent::internal {

enum class Access { read = 0, write = 1 };

template <Access access, class T>
void prefetch_lines(std::span<T> items) {
  const char* const bytes = reinterpret_cast<const char*>(items.data());
  for (std::size_t byte = 0; byte < items.size_bytes(); byte += 64) __builtin_prefetch(bytes + byte, static_cast<int>(access));
}

}  // namespace voroswarm::agent::internal
