#pragma once
// A run's output folder belongs to one run. Before a run starts, what an earlier run wrote there
// is removed, and a folder that holds something else is refused; every file is written under a
// temporary name and renamed when whole; summary.json comes last and says whether the run
// completed. So a file in a run folder is always a whole file of the run its summary describes.
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <string_view>

namespace voroswarm::report {

/// The files a run may leave in its folder.
std::span<const std::string_view> run_file_names();

/// The name a file has while it is being written.
std::filesystem::path partial_path(const std::filesystem::path& path);

/// Makes dir ready for a run whose resolved scenario is `resolved_yaml` (as scenario::to_yaml
/// writes it): creates it, or takes it when it is empty or holds an earlier run of the same
/// scenario, or, with overwrite, an earlier run of any scenario. Removes every file an earlier run
/// wrote but those named in `keep` (a world's journal it resumes from); never touches other files.
/// Throws scenario::ScenarioError naming the folder and what is in the way otherwise (other
/// files, or a run of another scenario without overwrite).
void prepare_run_folder(const std::filesystem::path& dir, const std::string& resolved_yaml, bool overwrite,
                        std::span<const std::string_view> keep = {});

/// Where the run in dir differs from a run of `resolved_yaml` ("line 12: 'a' there, 'b' in this
/// run", or "it has no scenario.yaml"); empty when it is a run of that scenario.
std::string scenario_difference(const std::filesystem::path& dir, const std::string& resolved_yaml);

/// "complete", "interrupted", or "" when dir holds no summary.json (a run that never finished).
std::string run_status(const std::filesystem::path& dir);

/// An output file that appears whole or not at all: written to partial_path(path) and renamed by
/// commit().
class OutputFile {
 public:
  /// Opens the partial file; throws std::runtime_error naming the path when it cannot.
  explicit OutputFile(std::filesystem::path path);
  std::ofstream& stream() { return out_; }
  /// Flushes, closes and renames; throws std::runtime_error naming the path when it cannot.
  void commit();

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

}  // namespace voroswarm::report
