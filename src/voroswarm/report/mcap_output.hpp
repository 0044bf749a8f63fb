#pragma once
// A run as an MCAP file that Foxglove opens: at the log rate, the drones and their cells as a
// foxglove.SceneUpdate on /scene (JSON encoding against Foxglove's schema names), and the
// observer's metrics as plottable messages on /metrics.
#include <ostream>

#include "voroswarm/scenario/scenario.hpp"
#include "voroswarm/sim/run.hpp"

namespace voroswarm::report {

/// Writes the run (its tracks: teams small enough to keep them) to `out` as MCAP. /scene holds
/// one SceneUpdate per log sample: per drone in the world an entity "drone i" with a sphere at
/// its position (at the mission altitude), an arrow of its commanded horizontal velocity (as long
/// as the way it flies in a second) and the line strip of its cell V_i ∩ Q ∩ B(p_i, r) on the
/// ground, plus the domain's outline; with perception the true "target" and each drone's
/// "estimate i" (a sphere of diameter 2 s on the ground); in clusters each "virtual agent k";
/// /metrics one voroswarm.Metrics {t, H, A, E, cvt_error, alive} per metrics sample. Times are
/// simulated seconds from 0.
void write_run_mcap(std::ostream& out, const scenario::Scenario& scenario, const sim::RunResult& result);

}  // namespace voroswarm::report
