#pragma once
// Counts every heap allocation of a test binary, to check that a loop makes none: replaces the
// global operator new/delete. Include it in exactly one source file of the binary.
#include <atomic>
#include <cstdlib>
#include <new>

namespace voroswarm::testing {
inline std::atomic<long> g_allocations{0};
}  // namespace voroswarm::testing

// The replacements are a matched pair (malloc/free); GCC cannot see that across a `new T`.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  ++voroswarm::testing::g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
