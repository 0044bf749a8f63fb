#include "apps/interrupt.hpp"

#include <csignal>

namespace voroswarm::apps {
namespace {

std::atomic<bool> stop_flag{false};
std::atomic<int> arrived{0};
struct sigaction previous_int, previous_term;

// The first signal asks the work to stop; a second one, while it winds down, ends the process as
// the signal would have without the guard.
extern "C" void on_signal(int signal_number) {
  if (stop_flag.exchange(true)) {
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  arrived.store(signal_number);
}

}  // namespace

static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "a signal handler may only touch lock-free atomics");

InterruptGuard::InterruptGuard() {
  stop_flag.store(false);
  arrived.store(0);
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

const std::atomic<bool>& InterruptGuard::stop_requested() const { return stop_flag; }
int InterruptGuard::signal_number() const { return arrived.load(); }

}  // namespace voroswarm::apps
