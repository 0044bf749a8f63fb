#pragma once
// The perception configurations' validate(): one message form, "field: expected ..., got value".
#include <stdexcept>
#include <string>

#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::perception::internal {

inline void require(bool ok, const char* field, const std::string& expected, double value) {
  if (!ok) throw std::invalid_argument(std::string(field) + ": expected " + expected + ", got " + format_number(value));
}

}  // namespace voroswarm::perception::internal
