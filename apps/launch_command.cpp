// `voroswarm launch [SCENARIO]`: the world and one agent process per drone on this machine, over
// DDS on the loopback interface under a tag of this launch's own, stopped cleanly: a signal to
// the launch goes to every process, and none outlives it.
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "apps/commands.hpp"
#include "apps/default_scenario.hpp"
#include "apps/interrupt.hpp"
#include "apps/network_options.hpp"
#include "apps/progress.hpp"
#include "voroswarm/net/agent_node.hpp"
#include "voroswarm/net/dds_crew.hpp"
#include "voroswarm/net/security.hpp"

namespace voroswarm::apps {
namespace {

struct LaunchOptions {
  std::string scenario_path, out_dir = "voroswarm-world";
  std::vector<std::string> overrides;
  NetworkOptions network;
  bool html = false, mcap = false, overwrite = false, quiet = false;
  std::string pace, reply_timeout;  // passed on to the world as given
};

// While the world waits for one drone the others hear nothing: their idle timeout must outlast
// the world's reply timeout, or one slow answer would end every other agent.
double agent_idle_timeout_s(const LaunchOptions& o) {
  const double reply_s = o.reply_timeout.empty() ? net::CrewOptions{}.reply_timeout_s : std::stod(o.reply_timeout);
  return std::max(net::AgentNodeOptions{}.idle_timeout_s, std::ceil(reply_s) + 30.0);
}

pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start a process (fork failed)");
  if (pid == 0) {
    execv("/proc/self/exe", argv.data());
    _exit(127);
  }
  return pid;
}

// Waits for pid until the deadline; its exit status, or -1 when it is still running. Adds the
// CPU time it used to cpu_s.
int wait_until(pid_t pid, std::chrono::steady_clock::time_point deadline, double* cpu_s = nullptr) {
  while (true) {
    int status = 0;
    struct rusage usage {};
    if (wait4(pid, &status, WNOHANG, &usage) == pid) {
      if (cpu_s) *cpu_s += static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) + 1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    if (std::chrono::steady_clock::now() >= deadline) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void launch(LaunchOptions& o) {
  const bool builtin = o.scenario_path.empty();
  const scenario::Scenario scenario = builtin ? scenario::parse_scenario(kDefaultRunScenarioYaml, "(built-in default scenario)", o.overrides)
                                              : scenario::load_scenario(o.scenario_path, o.overrides);
  const int drones = static_cast<int>(net::drone_ids(scenario).size());  // the team, and those that join mid-run
  net::NetworkConfig& n = o.network.network;
  n.loopback = true;
  if (n.tag.empty()) n.tag = "voroswarm-" + std::to_string(getpid());
  n.max_participants = std::max(n.max_participants, drones + 4);
  if (!o.network.keystore.empty() && !std::filesystem::exists(o.network.keystore)) {
    net::create_keystore(o.network.keystore, drones);
    if (!o.quiet) std::cerr << "launch: created the keystore " << o.network.keystore << "\n";
  }
  std::vector<std::string> common;
  if (!builtin) common.push_back(o.scenario_path);
  for (const std::string& s : o.overrides) common.insert(common.end(), {"--set", s});
  const std::vector<std::string> network = network_arguments(o.network);
  common.insert(common.end(), network.begin(), network.end());

  const InterruptGuard interrupt;
  std::vector<pid_t> agents;
  for (int id = 0; id < drones; ++id) {
    std::vector<std::string> args = {"voroswarm", "agent", "--id", std::to_string(id), "-q", "--idle-timeout", std::to_string(agent_idle_timeout_s(o))};
    args.insert(args.end(), common.begin(), common.end());
    agents.push_back(spawn(args));
  }
  std::vector<std::string> world = {"voroswarm", "world", "--out", o.out_dir};
  world.insert(world.end(), common.begin(), common.end());
  for (const auto& [on, flag] : {std::pair{o.html, "--html"}, {o.mcap, "--mcap"}, {o.overwrite, "--overwrite"}, {o.quiet, "-q"}})
    if (on) world.push_back(flag);
  if (!o.pace.empty()) world.insert(world.end(), {"--pace", o.pace});
  if (!o.reply_timeout.empty()) world.insert(world.end(), {"--reply-timeout", o.reply_timeout});
  const auto start = std::chrono::steady_clock::now();
  const pid_t world_pid = spawn(world);
  if (!o.quiet) std::cerr << "launch: the world and " << drones << " agents on tag " << n.tag << "\n";

  int status = -1;
  bool forwarded = false;
  double cpu_s = 0.0;
  std::vector<bool> reaped(agents.size(), false);
  while (status < 0) {
    for (std::size_t k = 0; k < agents.size(); ++k) {  // an agent gone early: the world carries on without it
      if (reaped[k]) continue;
      const int agent_status = wait_until(agents[k], std::chrono::steady_clock::now(), &cpu_s);
      if (agent_status < 0) continue;
      reaped[k] = true;
      if (agent_status != 0 && !interrupt.signal_number())
        std::cerr << "warning: launch: agent " << k << " ended with status " << agent_status << " while the world runs\n";
    }
    if (interrupt.signal_number() && !forwarded) {  // to every process: each winds down as it would alone
      for (const pid_t p : agents) kill(p, interrupt.signal_number());
      kill(world_pid, interrupt.signal_number());
      forwarded = true;
    }
    status = wait_until(world_pid, std::chrono::steady_clock::now() + std::chrono::milliseconds(100));
  }
  // The world told the agents the run is over; what is left after a few seconds is stopped.
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto grace = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  for (std::size_t k = 0; k < agents.size(); ++k)
    if (!reaped[k] && wait_until(agents[k], grace, &cpu_s) < 0) kill(agents[k], SIGKILL), waitpid(agents[k], nullptr, 0);
  if (!o.quiet)
    std::cerr << "launch: each agent process used " << shown(100.0 * cpu_s / (static_cast<double>(drones) * wall_s))
              << " % of a core on average over the world's " << shown(wall_s) << " s\n";
  if (interrupt.signal_number()) throw Interrupted("launch: stopped; the world's folder holds the run up to there", interrupt.signal_number());
  if (status != 0) throw RunFailed("the world process ended with status " + std::to_string(status));
}

}  // namespace

void register_launch(CLI::App& app) {
  auto o = std::make_shared<LaunchOptions>();
  CLI::App* c = app.add_subcommand("launch", "Run the world and one agent process per drone on this machine, over DDS (loopback)");
  c->add_option("scenario", o->scenario_path, "Scenario YAML (default: the built-in thesis 3.2.2 field test)");
  c->add_option("--out", o->out_dir, "Output directory (the world's)")->capture_default_str();
  c->add_option("--set", o->overrides, "Override a scenario key, as for run (repeatable)");
  c->add_flag("--html", o->html, "Also write run.html");
  c->add_flag("--mcap", o->mcap, "Also write run.mcap");
  c->add_flag("--overwrite", o->overwrite, "Replace an earlier run of another scenario in the output directory");
  c->add_flag("--quiet,-q", o->quiet, "Print nothing on success");
  c->add_option("--pace", o->pace, "Simulated seconds per wall-clock second at most, as for world");
  c->add_option("--reply-timeout", o->reply_timeout, "How long a drone may take to answer, as for world [s]")->check(CLI::NonNegativeNumber);
  c->add_option("--domain", o->network.network.domain_id, "DDS domain")->capture_default_str()->check(CLI::Range(0, 230));
  c->add_option("--tag", o->network.network.tag, "Discovery tag (default: one of this launch's own)");
  c->add_option("--keystore", o->network.keystore, "DDS Security with this swarm keystore (created for the team when missing)");
  set_action(*c, [o] { launch(*o); });
}

}  // namespace voroswarm::apps
