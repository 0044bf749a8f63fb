#pragma once
// metrics.csv, the observer's time series of a run: header t,H,A,E,cvt_error,alive,lag (and, for a
// mission with a hemisphere phase, sphere_H,sphere_cvt_error), one row per sample, numbers as the
// shortest text that reads back to the same double.
#include <filesystem>
#include <ostream>
#include <vector>

#include "voroswarm/sim/run.hpp"

namespace voroswarm::report {

/// The CSV header and one row per sample; E is empty when the range is unlimited, lag without
/// targets, the hemisphere's columns (written when `hemisphere`) outside its phase.
void write_metrics_csv(std::ostream& out, const std::vector<sim::MetricsSample>& metrics, bool hemisphere = false);

/// Reads a file written by write_metrics_csv; throws ScenarioError naming the file and line of a
/// bad row.
std::vector<sim::MetricsSample> read_metrics_csv(const std::filesystem::path& path);

}  // namespace voroswarm::report
