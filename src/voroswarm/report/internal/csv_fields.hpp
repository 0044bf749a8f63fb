#pragma once
// The comma-separated fields of one line of the run files, empty ones included (a trailing comma
// gives a last, empty field).
#include <string>
#include <vector>

namespace voroswarm::report::internal {

inline void split_csv_line(const std::string& line, std::vector<std::string>& fields) {
  fields.clear();
  std::size_t from = 0;
  for (std::size_t at; (at = line.find(',', from)) != std::string::npos; from = at + 1) fields.push_back(line.substr(from, at - from));
  fields.push_back(line.substr(from));
}

}  // namespace voroswarm::report::internal
