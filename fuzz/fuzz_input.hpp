#pragma once
// Reading a fuzzer's bytes as bounded values, so that every input is a meaningful case.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace voroswarm::fuzz {

class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  /// The next byte, 0 once the input is used up.
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  /// A number in [0, 1) from the next two bytes.
  double unit() { return (256.0 * byte() + byte()) / 65536.0; }
  /// A number in [lo, hi].
  double in(double lo, double hi) { return lo + unit() * (hi - lo); }
  /// 10^e for e in [lo, hi]: scales spread over orders of magnitude.
  double decade(double lo, double hi) { return std::pow(10.0, in(lo, hi)); }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

/// A broken property: print it and abort, which libFuzzer reports as a crash with the input.
[[noreturn]] inline void broken(const char* what) {
  std::fprintf(stderr, "property broken: %s\n", what);
  std::abort();
}

}  // namespace voroswarm::fuzz
