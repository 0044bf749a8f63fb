// The dependency rule of docs/architecture.md, checked on the source tree: a module includes only
// its own headers and the public headers of the modules its row of the table allows.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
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

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> found;
  std::string word;
  for (const char c : text + " ") {
    if ((c >= 'a' && c <= 'z') || c == '_') {
      word += c;
    } else if (!word.empty()) {
      found.push_back(word);
      word.clear();
    }
  }
  return found;
}

/// The rows "| `module` | holds | may use |" of the table under "## Modules".
Rules rules_of(const std::string& architecture_md) {
  Rules rules;
  std::istringstream lines(architecture_md);
  bool in_table = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| module | holds | may use |", 0) == 0) in_table = true;
    if (!in_table) continue;
    if (line.empty()) break;
    if (line.rfind("| `", 0) != 0) continue;
    const auto name_end = line.find('`', 3);
    const auto last_bar = line.find_last_of('|');  // the row's closing bar
    const auto previous_bar = line.find_last_of('|', last_bar - 1);
    if (name_end == std::string::npos || last_bar == std::string::npos || previous_bar == std::string::npos) continue;
    std::set<std::string>& allowed = rules[line.substr(3, name_end - 3)];
    for (const std::string& w : words(line.substr(previous_bar + 1, last_bar - previous_bar - 1))) allowed.insert(w);
  }
  return rules;
}

/// The module and whether the path is internal, of an include line "#include "voroswarm/<m>/...""; empty if none.
std::pair<std::string, bool> included_module(const std::string& line) {
  const auto hash = line.find_first_not_of(" \t");
  if (hash == std::string::npos || line[hash] != '#') return {"", false};
  const auto directive = line.find_first_not_of(" \t", hash + 1);
  if (directive == std::string::npos || line.compare(directive, 7, "include") != 0) return {"", false};
  const std::string prefix = "\"voroswarm/";
  const auto start = line.find(prefix, directive);
  if (start == std::string::npos) return {"", false};
  const auto name = start + prefix.size();
  const auto slash = line.find('/', name);
  if (slash == std::string::npos) return {"", false};
  return {line.substr(name, slash - name), line.compare(slash + 1, 9, "internal/") == 0};
}

/// "file:line: includes X" for every include under root/<module>/ that the rules do not allow, and
/// "module: not in the table" for a module folder the table does not list.
std::vector<std::string> violations(const fs::path& root, const Rules& rules) {
  std::vector<std::string> found;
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
        const auto [used, internal] = included_module(line);
        if (used.empty()) continue;
        const bool allowed = used == module || (rule->second.count(used) > 0 && !internal);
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
  ASSERT_GE(rules.size(), 10u) << "the module table of docs/architecture.md was not found";
  EXPECT_TRUE(rules.at("parallel").empty());
  EXPECT_EQ(rules.at("geometry"), std::set<std::string>{"parallel"});
  for (const std::string& v : violations(source / "src/voroswarm", rules)) ADD_FAILURE() << v;
}

// Only net/ knows the middleware: nothing else in the library or the command line includes DDS.
TEST(Architecture, OnlyTheNetModuleIncludesDds) {
  const fs::path source(VOROSWARM_SOURCE_DIR);
  std::size_t in_net = 0;
  for (const char* tree : {"src/voroswarm", "apps", "python"})
    for (const auto& entry : fs::recursive_directory_iterator(source / tree)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".hpp" && ext != ".cpp")) continue;
      std::ifstream in(entry.path());
      const bool net = fs::relative(entry.path(), source / "src/voroswarm").string().rfind("net/", 0) == 0;
      std::size_t number = 0;
      for (std::string line; std::getline(in, line);) {
        ++number;
        if (line.find("#include <dds/") == std::string::npos && line.find("#include \"dds/") == std::string::npos) continue;
        if (net) ++in_net;
        else ADD_FAILURE() << fs::relative(entry.path(), source).string() << ":" << number << ": includes DDS outside net/";
      }
    }
  EXPECT_GE(in_net, 1u) << "net/ was expected to include DDS";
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
