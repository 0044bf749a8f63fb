#pragma once
// What `voroswarm run` leaves in its output directory:
//   scenario.yaml        the resolved scenario (every default written out)
//   metrics.csv          t, H, A, E, cvt_error, alive
//   trajectories.csv     t, id, x, y, z, vx, vy, vz (streamed while running)
//   initial_positions.csv, final_positions.csv   id, x, y (readable by `voroswarm eval`)
//   summary.json         status (complete | interrupted), final metrics, wall time, real-time
//                        factor, version, seed; written last
//   metrics.svg, cells.svg
#include <filesystem>
#include <string>

#include "voroswarm/sim/run.hpp"

namespace voroswarm::report {

/// The summary as JSON text.
std::string summary_json(const scenario::Scenario& scenario, const sim::RunResult& result);

/// Writes everything but the streamed files (trajectories, commands, cells) into dir, which must
/// exist; summary.json last, with the run's status. cells.svg only with cells_figure (it grows
/// with the team and the trajectories: most of a large sweep's bytes).
void write_run_outputs(const std::filesystem::path& dir, const scenario::Scenario& scenario, const sim::RunResult& result,
                       bool cells_figure = true);

/// Writes text to path whole, under a temporary name renamed when done; throws
/// std::runtime_error naming the path when it cannot.
void write_text_file(const std::filesystem::path& path, const std::string& text);

/// Library version ("0.1.0").
const char* version();

}  // namespace voroswarm::report
