#include "apps/commands.hpp"

#include <iostream>

#include "apps/interrupt.hpp"
#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::apps {

void set_action(CLI::App& command, std::function<void()> body, const char* failure_prefix) {
  command.callback([body = std::move(body), failure_prefix]() {
    int status = 0;
    try {
      body();
    } catch (const Interrupted& e) {
      std::cerr << e.what() << "\n";
      status = e.status;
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

}  // namespace voroswarm::apps
