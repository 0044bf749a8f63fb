#pragma once
// Progress of long work on stderr: on a terminal one updating line (done, rate, time left); into
// a file or pipe one line at every tenth of the work. Silent for work that ends within its first
// two seconds, and when quiet.
#include <chrono>
#include <string>

namespace voroswarm::apps {

class Progress {
 public:
  /// `unit` names what is counted ("s simulated", "runs").
  Progress(std::string unit, bool quiet);
  ~Progress();

  /// `done` of `total` so far; `extra` is shown after the count (e.g. "real-time factor 35×").
  void update(double done, double total, const std::string& extra = "");

 private:
  std::string unit_;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_, last_;
  int tenths_shown_ = 0;
  bool drawn_ = false;
};

/// Number text for people: 3 significant digits, no exponent below a million ("35.2", "0.0451").
std::string shown(double v);

}  // namespace voroswarm::apps
