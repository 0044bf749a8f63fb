#include "voroswarm/report/run_folder.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <sstream>

#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::report {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("voroswarm_folder_" + std::to_string(::getpid()));
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path / name) << text; }
};

std::string error_of(const fs::path& dir, const std::string& yaml, bool overwrite) {
  try {
    prepare_run_folder(dir, yaml, overwrite);
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(RunFolder, ANewOrEmptyFolderIsTakenAndAReRunReplacesWhatTheEarlierRunWrote) {
  const TempDir dir;
  EXPECT_EQ(error_of(dir.path, "seed: 1\n", false), "");  // created
  EXPECT_TRUE(fs::is_directory(dir.path));
  dir.write("scenario.yaml", "seed: 1\n");
  dir.write("trajectories.csv", "t,id\n");
  dir.write("metrics.csv.partial", "t,H\n");
  EXPECT_EQ(error_of(dir.path, "seed: 1\n", false), "");
  // A run without trajectories must not leave the earlier run's file beside its own.
  EXPECT_FALSE(fs::exists(dir.path / "trajectories.csv"));
  EXPECT_FALSE(fs::exists(dir.path / "scenario.yaml"));
  EXPECT_FALSE(fs::exists(dir.path / "metrics.csv.partial"));
}

TEST(RunFolder, ARunOfAnotherScenarioOrForeignFilesAreRefusedUnlessOverwritten) {
  const TempDir dir;
  fs::create_directories(dir.path);
  dir.write("scenario.yaml", "seed: 1\nduration: 5\n");
  dir.write("metrics.csv", "t,H\n");
  EXPECT_EQ(error_of(dir.path, "seed: 1\nduration: 6\n", false),
            dir.path.string() + ": holds a run of another scenario (line 2: 'duration: 5' there, 'duration: 6' in this run); "
                                "pass --overwrite to replace it, or choose another folder");
  EXPECT_TRUE(fs::exists(dir.path / "metrics.csv"));  // nothing removed by a refusal
  dir.write("notes.txt", "mine");
  EXPECT_NE(error_of(dir.path, "seed: 1\nduration: 5\n", false).find("holds files that no run writes ('notes.txt')"),
            std::string::npos);
  EXPECT_EQ(error_of(dir.path, "seed: 1\nduration: 6\n", true), "");
  EXPECT_FALSE(fs::exists(dir.path / "metrics.csv"));
  EXPECT_TRUE(fs::exists(dir.path / "notes.txt"));  // not a run's file: left alone
}

TEST(RunFolder, AnOutputFileAppearsOnlyWhole) {
  const TempDir dir;
  fs::create_directories(dir.path);
  {
    OutputFile file(dir.path / "metrics.csv");
    file.stream() << "t,H\n0,1\n";
    EXPECT_FALSE(fs::exists(dir.path / "metrics.csv"));
    EXPECT_TRUE(fs::exists(dir.path / "metrics.csv.partial"));
    file.commit();
  }
  EXPECT_FALSE(fs::exists(dir.path / "metrics.csv.partial"));
  std::ifstream in(dir.path / "metrics.csv");
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "t,H\n0,1\n");
  EXPECT_EQ(run_status(dir.path), "");
  dir.write("summary.json", "{\"status\": \"interrupted\"}");
  EXPECT_EQ(run_status(dir.path), "interrupted");
}

}  // namespace
}  // namespace voroswarm::report
