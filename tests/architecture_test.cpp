// The dependency rule of docs/architecture.md, checked on the source tree: a module includes only
// its own headers and the public headers of the modules its row of the table allows.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Rules = std::map<std::string, std::set<std::string>>;  // module -> modules it may use

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The rows "| `module` | holds | may use |" of the table under "## Modules".
Rules rules_of(const std::string& architecture_md) {
  Rules rules;
  std::istringstream lines(architecture_md);
  const std::regex row(R"(^\| `([a-z_]+)` \|[^|]*\| ([^|]*) \|\s*$)");
  bool in_table = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| module | holds | may use |", 0) == 0) in_table = true;
    if (!in_table) continue;
    if (line.empty()) break;
    std::smatch m;
    if (!std::regex_match(line, m, row)) continue;
    std::set<std::string>& allowed = rules[m[1]];
    const std::regex name("[a-z_]+");
    const std::string used = m[2];
    for (auto it = std::sregex_iterator(used.begin(), used.end(), name); it != std::sregex_iterator(); ++it)
      allowed.insert(it->str());
  }
  return rules;
}

/// "file:line: includes X" for every include under root/<module>/ that the rules do not allow, and
/// "module: not in the table" for a module folder the table does not list.
std::vector<std::string> violations(const fs::path& root, const Rules& rules) {
  std::vector<std::string> found;
  const std::regex include(R"re(^\s*#\s*include\s+"voroswarm/([a-z_]+)/(internal/)?[^"]*")re");
  for (const auto& folder : fs::directory_iterator(root)) {
    if (!folder.is_directory()) continue;
    const std::string module = folder.path().filename().string();
    const auto rule = rules.find(module);
    if (rule == rules.end()) {
      found.push_back(module + ": not in the table of docs/architecture.md");
      continue;
    }
    for (const auto& entry : fs::recursive_directory_iterator(folder.path())) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".hpp" && ext != ".cpp")) continue;
      std::istringstream lines(read(entry.path()));
      int number = 0;
      for (std::string line; std::getline(lines, line);) {
        ++number;
        std::smatch m;
        if (!std::regex_search(line, m, include)) continue;
        const std::string used = m[1];
        const bool own = used == module;
        const bool allowed = own || (rule->second.count(used) > 0 && !m[2].matched);
        if (!allowed)
          found.push_back(fs::relative(entry.path(), root).string() + ":" + std::to_string(number) + ": includes " +
                          line.substr(line.find('"')));
      }
    }
  }
  return found;
}

TEST(Architecture, EveryIncludeFollowsTheDependencyRule) {
  const fs::path source(VOROSWARM_SOURCE_DIR);
  const Rules rules = rules_of(read(source / "docs/architecture.md"));
  ASSERT_GE(rules.size(), 9u) << "the module table of docs/architecture.md was not found";
  EXPECT_TRUE(rules.at("geometry").empty());
  for (const std::string& v : violations(source / "src/voroswarm", rules)) ADD_FAILURE() << v;
}

TEST(Architecture, TheCheckFindsAnUpwardIncludeAndAnotherModulesInternals) {
  const fs::path root =
      fs::temp_directory_path() / ("voroswarm_arch_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(root);
  fs::create_directories(root / "geometry");
  fs::create_directories(root / "density");
  std::ofstream(root / "geometry/a.hpp") << "#include \"voroswarm/density/density.hpp\"\n";
  std::ofstream(root / "density/b.cpp") << "#include <vector>\n#include \"voroswarm/geometry/vec2.hpp\"\n"
                                        << "  #include \"voroswarm/geometry/internal/clip_polygon.hpp\"\n";
  const Rules rules =
      rules_of("| module | holds | may use |\n|---|---|---|\n| `geometry` | x | — |\n| `density` | y | geometry |\n");
  const std::vector<std::string> found = violations(root, rules);
  fs::remove_all(root);
  ASSERT_EQ(found.size(), 2u);
  std::set<std::string> what(found.begin(), found.end());
  EXPECT_EQ(what.count("geometry/a.hpp:1: includes \"voroswarm/density/density.hpp\""), 1u);
  EXPECT_EQ(what.count("density/b.cpp:3: includes \"voroswarm/geometry/internal/clip_polygon.hpp\""), 1u);
}

}  // namespace
