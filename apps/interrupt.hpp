#pragma once
// SIGINT and SIGTERM while a command runs: the first asks the work to stop (the flag), so that it
// ends promptly with its outputs whole and marked interrupted; a second ends the process at once.
// The handlers before are restored when the guard goes.
#include <atomic>
#include <stdexcept>

namespace voroswarm::apps {

class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// Becomes true at the first SIGINT or SIGTERM.
  const std::atomic<bool>& stop_requested() const;
  /// The signal that arrived, or 0.
  int signal_number() const;
};

/// Thrown after interrupted work has written what it has; the command exits with status
/// 128 + the signal's number, as a shell reports a process ended by that signal.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(const std::string& what, int signal_number) : std::runtime_error(what), status(128 + signal_number) {}
  int status;
};

}  // namespace voroswarm::apps
