#include "voroswarm/report/run_folder.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::report {
namespace fs = std::filesystem;
namespace {

constexpr std::array<std::string_view, 19> kRunFiles = {
    "scenario.yaml", "metrics.csv", "trajectories.csv", "commands.csv", "cells.csv", "perception.csv", "initial_positions.csv",
    "final_positions.csv", "metrics.svg", "cells.svg", "commands.svg", "flight.svg", "safety.svg", "perception.svg", "geo.geojson", "run.mcap", "run.html", "summary.json", "world.journal"};

bool is_run_file(const std::string& name) {
  for (const std::string_view f : kRunFiles)
    if (name == f || name == std::string(f) + ".partial") return true;
  return false;
}

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// "line N: 'a' here, 'b' in the new run" for the first line where two texts differ.
std::string first_difference(const std::string& old_text, const std::string& new_text) {
  std::istringstream a(old_text), b(new_text);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(a, la)), more_b = static_cast<bool>(std::getline(b, lb));
    if (!more_a && !more_b) return "";
    if (!more_a || !more_b || la != lb)
      return "line " + std::to_string(line) + ": '" + (more_a ? la : "(end)") + "' there, '" + (more_b ? lb : "(end)") +
             "' in this run";
  }
}

}  // namespace

std::span<const std::string_view> run_file_names() { return kRunFiles; }

fs::path partial_path(const fs::path& path) { return fs::path(path.string() + ".partial"); }

void prepare_run_folder(const fs::path& dir, const std::string& resolved_yaml, bool overwrite, std::span<const std::string_view> keep) {
  if (fs::exists(dir) && !fs::is_directory(dir)) throw scenario::ScenarioError(dir.string() + ": exists and is not a folder");
  fs::create_directories(dir);
  std::vector<std::string> foreign, ours;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    (entry.is_regular_file() && is_run_file(name) ? ours : foreign).push_back(name);
  }
  std::sort(foreign.begin(), foreign.end());
  if (!foreign.empty() && !overwrite)
    throw scenario::ScenarioError(dir.string() + ": holds files that no run writes ('" + foreign.front() + "'" +
                                  (foreign.size() > 1 ? " and " + std::to_string(foreign.size() - 1) + " more" : "") +
                                  "); choose an empty folder, or pass --overwrite (a run's own files are replaced, "
                                  "others are left alone)");
  if (!ours.empty() && !overwrite) {
    const std::string difference = scenario_difference(dir, resolved_yaml);
    if (!difference.empty())
      throw scenario::ScenarioError(dir.string() + ": holds a run of another scenario (" + difference +
                                    "); pass --overwrite to replace it, or choose another folder");
  }
  for (const std::string& name : ours)
    if (std::find(keep.begin(), keep.end(), name) == keep.end()) fs::remove(dir / name);
}

std::string scenario_difference(const fs::path& dir, const std::string& resolved_yaml) {
  const fs::path earlier = dir / "scenario.yaml";
  return fs::exists(earlier) ? first_difference(read_all(earlier), resolved_yaml) : "it has no scenario.yaml";
}

std::string run_status(const fs::path& dir) {
  const fs::path summary = dir / "summary.json";
  if (!fs::exists(summary)) return "";
  try {
    const nlohmann::json j = nlohmann::json::parse(read_all(summary));
    return j.value("status", std::string());
  } catch (const nlohmann::json::exception&) {
    return "";
  }
}

OutputFile::OutputFile(fs::path path) : path_(std::move(path)), out_(partial_path(path_), std::ios::binary) {
  if (!out_) throw std::runtime_error("cannot write " + partial_path(path_).string());
}

void OutputFile::commit() {
  out_.close();
  if (!out_) throw std::runtime_error("cannot write " + partial_path(path_).string());
  fs::rename(partial_path(path_), path_);
}

}  // namespace voroswarm::report
