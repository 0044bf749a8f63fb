#pragma once
// A part's validate() run with the part's name put before its message ("perception.camera.fx: ...").
#include <stdexcept>
#include <string>

namespace voroswarm::agent::internal {

inline void prefixed(const char* prefix, auto&& check) {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(prefix) + e.what());
  }
}

}  // namespace voroswarm::agent::internal
