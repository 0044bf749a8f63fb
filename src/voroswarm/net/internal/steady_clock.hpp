#pragma once
// Real time for the runtime's waits and timeouts: the steady clock, in seconds.
#include <chrono>

namespace voroswarm::net::internal {

using Clock = std::chrono::steady_clock;

inline Clock::duration seconds(double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }
inline double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
inline double seconds_until(Clock::time_point t) { return std::chrono::duration<double>(t - Clock::now()).count(); }
inline Clock::time_point seconds_from_now(double s) { return Clock::now() + seconds(s); }

}  // namespace voroswarm::net::internal
