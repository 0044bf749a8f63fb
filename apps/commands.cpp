#include "apps/commands.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "apps/interrupt.hpp"
#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::apps {

void add_threads_option(CLI::App& command, std::size_t& threads) {
  command.add_option("--threads", threads, "Threads for the run's per-agent work, 0 for every core (same outputs for any count)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{0}, std::size_t{1024}));
}

void set_action(CLI::App& command, std::function<void()> body, const char* failure_prefix) {
  command.callback([body = std::move(body), failure_prefix]() {
    int status = 0;
    try {
      body();
    } catch (const Interrupted& e) {
      std::cerr << e.what() << "\n";
      status = e.status;
    } catch (const RunFailed& e) {
      std::cerr << "error: " << e.what() << "\n";
      status = kExitRunFailed;
    } catch (const scenario::ScenarioError& e) {
      std::cerr << "error: " << e.what() << "\n";
      status = kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << failure_prefix << ": " << e.what() << "\n";
      status = 1;
    }
    if (status != 0) throw CLI::RuntimeError(status);  // main() turns it into the exit status
  });
}

void warn_crashes(std::span<const sim::Crash> crashes, const std::string& where) {
  constexpr std::size_t kShown = 10;
  for (std::size_t k = 0; k < std::min(crashes.size(), kShown); ++k) {
    char t[32];
    std::snprintf(t, sizeof t, "%.3f", crashes[k].t_s);
    std::cerr << "warning: " << where << "drone " << crashes[k].id << " crashed at t = " << t << " s: " << crashes[k].reason << "\n";
  }
  if (crashes.size() > kShown)
    std::cerr << "warning: " << where << "and " << crashes.size() - kShown << " more crashed (summary.json lists them all)\n";
}

}  // namespace voroswarm::apps
