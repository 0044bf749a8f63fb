#include "voroswarm/geometry/number_text.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace voroswarm {
namespace {

// The reference: the standard library's correctly rounded fixed notation.
std::string to_chars_fixed(double v, int decimals) {
  char buffer[400];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, decimals).ptr);
}

std::string fixed(double v, int decimals) {
  std::string text = "x";  // appended to, not replaced
  append_fixed(text, v, decimals);
  return text.substr(1);
}

TEST(NumberText, FixedDecimalsAreToCharsOnEdgeValues) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> values = {0.0, -0.0, 1.0, -1.0, 0.5, 1.5, 2.5, -2.5, 0.125, 0.375, 0.03125, -0.03125, 1e-300,
                                std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(), 9.99995,
                                0.99999999995, 999.9995, 1e15, 9007199254740993.0, 4503599627370495.5, 0x1p62, 0x1p63,
                                -0x1p63, 0x1p64, 1e300, std::numeric_limits<double>::max(), inf, -inf, -1e-12};
  for (int decimals = 0; decimals <= 9; ++decimals)
    for (const double v : values) EXPECT_EQ(fixed(v, decimals), to_chars_fixed(v, decimals)) << v << " to " << decimals;
  EXPECT_EQ(fixed(std::nan(""), 3), to_chars_fixed(std::nan(""), 3));
}

// Exact binary ties k/2^j with j up to the decimals: where a formatter rounding by floating-point
// arithmetic goes wrong, and where to_chars rounds to even.
TEST(NumberText, FixedDecimalsRoundExactTiesToEven) {
  for (int decimals = 0; decimals <= 6; ++decimals)
    for (int j = 1; j <= decimals + 1; ++j)
      for (int k = -3000; k <= 3000; ++k) {
        const double v = std::ldexp(static_cast<double>(k), -j);
        ASSERT_EQ(fixed(v, decimals), to_chars_fixed(v, decimals)) << v << " to " << decimals;
      }
}

TEST(NumberText, FixedDecimalsAreToCharsOnRandomValues) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-30.0, 22.0), unit(-1.0, 1.0);
  std::uniform_int_distribution<std::uint64_t> any_bits;
  for (int trial = 0; trial < 200000; ++trial) {
    const int decimals = trial % 10;
    const double v = unit(rng) * std::pow(10.0, exponent(rng));
    ASSERT_EQ(fixed(v, decimals), to_chars_fixed(v, decimals)) << v << " to " << decimals;
    const double raw = std::bit_cast<double>(any_bits(rng));  // every exponent, NaNs included
    ASSERT_EQ(fixed(raw, decimals), to_chars_fixed(raw, decimals)) << raw << " to " << decimals;
    // The doubles on either side of a decimal halfway point, where the rounding turns.
    const double halfway = (std::round(v * std::pow(10.0, decimals)) + 0.5) / std::pow(10.0, decimals);
    for (const double w : {std::nextafter(halfway, -1e300), halfway, std::nextafter(halfway, 1e300)})
      ASSERT_EQ(fixed(w, decimals), to_chars_fixed(w, decimals)) << w << " to " << decimals;
  }
}

}  // namespace
}  // namespace voroswarm
