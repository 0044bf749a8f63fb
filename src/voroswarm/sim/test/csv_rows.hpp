#pragma once
// Test helper: the numeric rows of a CSV text, header skipped.
#include <sstream>
#include <string>
#include <vector>

namespace voroswarm::sim::testing {

inline std::vector<std::vector<double>> numeric_rows(const std::string& csv) {
  std::vector<std::vector<double>> rows;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line)) {
    std::vector<double>& row = rows.emplace_back();
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(std::stod(f));
  }
  return rows;
}

}  // namespace voroswarm::sim::testing
