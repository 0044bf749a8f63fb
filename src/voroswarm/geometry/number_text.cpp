#include "voroswarm/geometry/number_text.hpp"

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>

namespace voroswarm {

std::string format_number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
}

namespace {

__extension__ typedef unsigned __int128 Wide;  // GCC's and Clang's, for m 10^d < 2^83

constexpr auto kPowersOfTen = [] {
  std::array<std::uint64_t, 10> p{};
  p[0] = 1;
  for (std::size_t k = 1; k < p.size(); ++k) p[k] = 10 * p[k - 1];
  return p;
}();

// |v| = m 2^e with m < 2^53 is v 10^d = m 10^d 2^e: for e < 0 an integer m 10^d (< 2^83) shifted
// right by −e, whose remainder against half the divisor rounds it exactly; for e >= 0 an integer.
// Returns false where the scaled value may not fit in 64 bits.
bool scaled_rounded(double magnitude, int decimals, std::uint64_t& scaled) {
  const auto bits = std::bit_cast<std::uint64_t>(magnitude);
  const auto biased = static_cast<int>(bits >> 52);
  const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
  const std::uint64_t m = biased == 0 ? fraction : fraction | (std::uint64_t{1} << 52);
  const int e = (biased == 0 ? 1 : biased) - 1075;
  if (e >= 0) {
    if (e > 10) return false;  // beyond 2^63
    const Wide value = static_cast<Wide>(m << e) * kPowersOfTen[static_cast<std::size_t>(decimals)];
    if (value >> 64 != 0) return false;
    scaled = static_cast<std::uint64_t>(value);
    return true;
  }
  const Wide n = static_cast<Wide>(m) * kPowersOfTen[static_cast<std::size_t>(decimals)];
  const int shift = -e;
  if (shift >= 100) {  // n < 2^83: below half of 2^shift, so it rounds to 0
    scaled = 0;
    return true;
  }
  const Wide q = n >> shift, remainder = n - (q << shift), half = static_cast<Wide>(1) << (shift - 1);
  if (q >> 64 != 0) return false;
  scaled = static_cast<std::uint64_t>(q) + ((remainder > half || (remainder == half && (q & 1) != 0)) ? 1 : 0);
  return true;
}

}  // namespace

void append_fixed(std::string& text, double v, int decimals) {
  std::uint64_t scaled = 0;
  if (decimals < 0 || decimals > 9 || !std::isfinite(v) || !scaled_rounded(std::abs(v), decimals, scaled)) {
    char buffer[400];
    text.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, decimals).ptr);
    return;
  }
  char digits[32];
  char* const end = digits + sizeof digits;
  char* p = end;
  for (int k = 0; k < decimals; ++k, scaled /= 10) *--p = static_cast<char>('0' + scaled % 10);
  if (decimals > 0) *--p = '.';
  do {
    *--p = static_cast<char>('0' + scaled % 10);
    scaled /= 10;
  } while (scaled != 0);
  if (std::signbit(v)) *--p = '-';
  text.append(p, end);
}

}  // namespace voroswarm
