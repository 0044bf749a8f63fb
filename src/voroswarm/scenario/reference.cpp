// docs/scenario.md, written from the key table.
#include <string>

#include "voroswarm/scenario/internal/key_table.hpp"
#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::scenario {
namespace {

std::string cell(const std::string& s) {
  std::string out;
  for (const char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string scenario_reference_markdown() {
  std::string md =
      "# Scenario keys\n\n"
      "Every key a scenario file may hold, with its unit and default. Sections are YAML mappings;\n"
      "`radio.range` is `range` inside `radio:`. A key left out takes its default; a key or section\n"
      "given as nothing (`duration:`, `~`) is an error, as are unknown and repeated keys.\n"
      "`voroswarm run --set key=value` sets any key or\n"
      "section; a section given as a mapping (`--set \"radio={range: 20, loss: 0.1}\"`) changes only\n"
      "the keys it names. The resolved scenario that `voroswarm run` writes lists every key that\n"
      "applies, defaults included, and reads back to the same run.\n\n"
      "This page is generated from the scenario module's key table (`voroswarm keys` prints it),\n"
      "so it is the list the reader checks against.\n";
  std::string section = "\x01";
  for (const internal::Key& k : internal::scenario_keys()) {
    const auto dot = k.path.find('.');
    const std::string top = dot == std::string::npos ? "" : k.path.substr(0, dot);
    if (top != section) {
      section = top;
      md += "\n## " + (top.empty() ? std::string("Top level") : "`" + top + "`") + "\n\n";
      md += "| key | value | unit | default | meaning |\n|---|---|---|---|---|\n";
    }
    std::string meaning = k.doc;
    if (!k.applies_doc.empty()) meaning += (meaning.empty() ? "" : "; ") + k.applies_doc;
    if (k.required && k.path != "domain") meaning += "; " + k.required_doc;
    md += "| `" + k.path + "` | " + cell(k.value) + " | " + cell(k.unit) + " | " + cell(k.default_doc) + " | " + cell(meaning) +
          " |\n";
  }
  md += "\n## Checks across keys\n\n";
  for (const internal::Rule& r : internal::scenario_rules()) md += "- `" + r.key + "`: " + r.doc + "\n";
  return md;
}

}  // namespace voroswarm::scenario
