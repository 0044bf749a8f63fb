#include <cmath>
#include <set>
#include <sstream>

#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::scenario {

std::vector<AgentPosition> parse_positions_csv(std::string_view text, const std::string& source_name) {
  auto fail = [&](std::size_t line, const std::string& what) -> void {
    throw ScenarioError(source_name + ":" + std::to_string(line) + ": " + what);
  };
  auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  std::vector<AgentPosition> agents;
  std::set<std::int32_t> seen;
  // A UTF-8 byte-order mark (spreadsheets write one) is no part of the header.
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  std::istringstream lines{std::string(text)};
  std::string line;
  std::size_t number = 0;
  bool header = false;
  while (std::getline(lines, line)) {
    ++number;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    std::vector<std::string> fields;
    std::istringstream cells(line);
    for (std::string f; std::getline(cells, f, ',');) fields.push_back(trim(f));
    if (!header) {
      if (fields != std::vector<std::string>{"id", "x", "y"})
        fail(number, "expected the header 'id,x,y', got '" + trim(line) + "'");
      header = true;
      continue;
    }
    if (fields.size() != 3) fail(number, "expected 3 fields id,x,y, got " + std::to_string(fields.size()));
    AgentPosition a;
    std::size_t used = 0;
    try {
      const long id = std::stol(fields[0], &used);
      if (used != fields[0].size() || id < 0 || id > 2147483647L) throw std::invalid_argument("id");
      a.id = static_cast<std::int32_t>(id);
    } catch (const std::exception&) {
      fail(number, "id: expected a non-negative integer, got '" + fields[0] + "'");
    }
    for (int c = 0; c < 2; ++c) {
      const char* name = c == 0 ? "x" : "y";
      try {
        a.p_W[c] = std::stod(fields[1 + c], &used);
        if (used != fields[1 + c].size() || !std::isfinite(a.p_W[c])) throw std::invalid_argument(name);
      } catch (const std::exception&) {
        fail(number, std::string(name) + ": expected a finite number, got '" + fields[1 + c] + "'");
      }
    }
    if (!seen.insert(a.id).second) fail(number, "id: " + std::to_string(a.id) + " appears twice");
    agents.push_back(a);
  }
  if (!header) fail(number, "expected the header 'id,x,y'");
  if (agents.empty()) fail(number, "no agents listed");
  return agents;
}

}  // namespace voroswarm::scenario
