#include "voroswarm/geometry/number_text.hpp"

#include <charconv>
#include <cmath>

namespace voroswarm {

std::string format_number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
}

}  // namespace voroswarm
