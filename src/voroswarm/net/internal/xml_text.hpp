#pragma once
// Text inside Cyclone's XML configuration: tags, file paths.
#include <string>

namespace voroswarm::net::internal {

inline std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
  return out;
}

}  // namespace voroswarm::net::internal
