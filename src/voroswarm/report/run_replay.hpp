#pragma once
// A recorded run folder (as `voroswarm run` leaves it) as the replay viewer shows it.
#include <filesystem>

#include "voroswarm/report/replay.hpp"

namespace voroswarm::report {

struct RunReplayOptions {
  /// Longer runs show every k-th log sample (and the last): at most max_frames frames, and at
  /// most max_positions drone positions over all frames (a 10 000-drone run: 100 frames).
  std::size_t max_frames = 2000;
  std::size_t max_positions = 1'000'000;
  std::size_t max_cells = 256;  ///< larger teams are shown without their cells
};

/// Reads dir's scenario.yaml, trajectories.csv and metrics.csv: a frame per log sample (fewer
/// for long runs), each drone in the world at its true position with its true cell V_i ∩ Q ∩
/// B(p_i, r) among the others (geometry::build_team_cells), the true density φ(·, t), and with
/// perception.csv the true target and each drone's estimate. Throws
/// scenario::ScenarioError naming the file (and line) that is missing or malformed.
ReplayRun read_run_replay(const std::filesystem::path& dir, const RunReplayOptions& options = {});

/// Writes `page` (default: dir/run.html), the replay page of the run in dir, whole or not at all;
/// returns its path. Throws as read_run_replay and replay_html do.
std::filesystem::path write_replay_page(const std::filesystem::path& dir, const std::filesystem::path& page = {});

}  // namespace voroswarm::report
