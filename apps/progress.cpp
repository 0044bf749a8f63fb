#include "apps/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace voroswarm::apps {
namespace {

std::string duration_text(double s) {
  char b[32];
  if (s < 90) std::snprintf(b, sizeof b, "%.0f s", s);
  else if (s < 5400) std::snprintf(b, sizeof b, "%.0f min", s / 60);
  else std::snprintf(b, sizeof b, "%.1f h", s / 3600);
  return b;
}

}  // namespace

std::string shown(double v) {
  char b[32];
  if (!std::isfinite(v)) return v > 0 ? "inf" : v < 0 ? "-inf" : "nan";
  if (v != 0.0 && (std::abs(v) >= 1e6 || std::abs(v) < 1e-3)) std::snprintf(b, sizeof b, "%.3g", v);
  else std::snprintf(b, sizeof b, "%.*f", std::abs(v) >= 100 ? 0 : std::abs(v) >= 10 ? 1 : std::abs(v) >= 1 ? 2 : 4, v);
  return b;
}

Progress::Progress(std::string unit, bool quiet)
    : unit_(std::move(unit)), quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() {
  if (drawn_ && tty_) std::fprintf(stderr, "\n");
}

void Progress::update(double done, double total, const std::string& extra) {
  if (quiet_ || total <= 0) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  if (elapsed_s < 2.0) return;
  const double share = std::min(1.0, done / total);
  const int tenths = static_cast<int>(share * 10.0);
  if (tty_ ? now - last_ < std::chrono::milliseconds(250) && share < 1.0 : tenths <= tenths_shown_) return;
  last_ = now;
  tenths_shown_ = tenths;
  const std::string left = share > 0 ? ", about " + duration_text(elapsed_s * (1.0 - share) / share) + " left" : "";
  std::fprintf(stderr, "%s  %s / %s %s  [%3.0f%%]%s%s%s", tty_ ? "\r" : "", shown(done).c_str(), shown(total).c_str(),
               unit_.c_str(), 100.0 * share, extra.empty() ? "" : ", ", extra.c_str(), left.c_str());
  std::fprintf(stderr, tty_ ? "   " : "\n");
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace voroswarm::apps
