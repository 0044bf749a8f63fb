// A world that dies and resumes from its journal flies the run that never stopped, bit for bit:
// against a run of the same crew without a stop, with a drone silent for a while (misses are
// replayed too) and with the journal's last record cut short.
#include "voroswarm/sim/journaled_crew.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <map>

#include "voroswarm/scenario/yaml_reader.hpp"
#include "voroswarm/sim/simulation.hpp"

namespace voroswarm::sim {
namespace {

constexpr const char* kTeam = R"(
seed: 7
duration: 4
domain: {square: 60}
density: {gaussians: [{mean: [40, 40], sigma: 8, weight: 1}]}
sensing: {range: 20}
team: {count: 5, spawn: {radius: 15}}
radio: {range: 40, loss: 0.2, latency: 0.05}
noise: {position: 0.5}
controller: {max_speed: 3}
)";

// The drones' software outside the simulation, as agent processes behave: each answers from its
// own agent; drone 2 says nothing from 1 s to 2 s; asked again for an answer already given (a
// world that died after asking), it gives the same one without ticking again.
class AgentsCrew final : public RemoteCrew {
 public:
  explicit AgentsCrew(const Simulation& sim) {
    for (std::size_t i = 0; i < sim.size(); ++i) agents_.emplace_back(sim.agent(i).id(), sim.agent_config(), sim.agent(i).belief());
  }
  void measure(std::size_t slot, const agent::Measurement& m) override { agents_[slot].measure(m); }
  void see_obstacles(std::size_t slot, std::span<const agent::Obstacle> o) override { agents_[slot].see_obstacles(o); }
  void update_belief(std::size_t slot, const agent::DensityBelief& b) override { agents_[slot].update_belief(b); }
  void see(std::size_t slot, std::span<const perception::Detection> d) override { agents_[slot].see(d); }
  void sensed(std::int64_t, double, std::span<const std::uint8_t>) override {}
  void receive(std::size_t slot, const agent::Beacon& b) override { agents_[slot].receive(b); }
  void beacons(std::int64_t, double now_s, std::span<const std::uint8_t> in, std::vector<std::optional<agent::Beacon>>& out) override {
    out.assign(agents_.size(), std::nullopt);
    for (std::size_t i = 0; i < agents_.size(); ++i)
      if (in[i] && !silent(i, now_s)) out[i] = agents_[i].beacon(now_s);
  }
  void tick(std::int64_t step, double now_s, std::span<const std::uint8_t> in, std::vector<std::optional<agent::SetPoint>>& out) override {
    if (const auto given = ticked_.find(step); given != ticked_.end()) return void(out = given->second);
    out.assign(agents_.size(), std::nullopt);
    for (std::size_t i = 0; i < agents_.size(); ++i)
      if (in[i] && !silent(i, now_s)) out[i] = agents_[i].tick(now_s);
    ticked_[step] = out;
  }

 private:
  static bool silent(std::size_t slot, double now_s) { return slot == 2 && now_s >= 1.0 && now_s < 2.0; }
  std::vector<agent::Agent> agents_;
  std::map<std::int64_t, std::vector<std::optional<agent::SetPoint>>> ticked_;
};

scenario::Scenario team() { return scenario::parse_scenario(kTeam, "team.yaml"); }

std::filesystem::path journal_path(const char* name) {
  return std::filesystem::temp_directory_path() / ("voroswarm-journal-" + std::string(name) + "-" + std::to_string(::getpid()));
}

std::vector<vehicle::VehicleState> final_states(const Simulation& sim) {
  std::vector<vehicle::VehicleState> s;
  for (std::size_t i = 0; i < sim.size(); ++i) s.push_back(sim.vehicle_state(i));
  return s;
}

void expect_same_bits(const std::vector<vehicle::VehicleState>& a, const std::vector<vehicle::VehicleState>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(std::memcmp(a[i].p_W.data(), b[i].p_W.data(), sizeof(double) * 3), 0) << "drone " << i;
    EXPECT_EQ(std::memcmp(a[i].v_W.data(), b[i].v_W.data(), sizeof(double) * 3), 0) << "drone " << i;
  }
}

// The run that never stopped, and one whose world dies after `steps` steps (its last journal
// record cut by `torn` bytes) and resumes with the same drones.
std::pair<std::vector<vehicle::VehicleState>, std::vector<vehicle::VehicleState>> stopped_and_resumed(int steps, int torn) {
  const scenario::Scenario s = team();
  const std::string yaml = scenario::to_yaml(s);
  Simulation whole(s);
  AgentsCrew crew_whole(whole);
  const std::filesystem::path path = journal_path("whole");
  Journal journal_whole(path, yaml, whole.size(), false);
  JournaledCrew journaled_whole(crew_whole, journal_whole);
  whole.set_remote_crew(&journaled_whole);
  while (!whole.finished()) whole.step();

  const std::filesystem::path stopped_path = journal_path("stopped");
  auto first = std::make_unique<Simulation>(s);
  AgentsCrew drones(*first);  // they outlive their world
  {
    Journal journal(stopped_path, yaml, first->size(), false);
    JournaledCrew journaled(drones, journal);
    first->set_remote_crew(&journaled);
    for (int k = 0; k < steps; ++k) first->step();
  }
  first.reset();
  if (torn > 0) std::filesystem::resize_file(stopped_path, std::filesystem::file_size(stopped_path) - static_cast<std::uintmax_t>(torn));
  Simulation again(s);
  Journal journal(stopped_path, yaml, again.size(), true);
  EXPECT_FALSE(journal.read_back().empty());
  JournaledCrew journaled(drones, journal);
  again.set_remote_crew(&journaled);
  while (!again.finished()) again.step();
  std::filesystem::remove(path), std::filesystem::remove(stopped_path);
  return {final_states(whole), final_states(again)};
}

TEST(JournaledCrew, AWorldResumedFromItsJournalFliesTheRunThatNeverStopped) {
  for (const int steps : {1, 57, 150, 233}) {  // before, during and after drone 2's silence
    const auto [whole, resumed] = stopped_and_resumed(steps, 0);
    expect_same_bits(whole, resumed);
  }
}

TEST(JournaledCrew, ALastRecordCutShortIsAskedForAgain) {
  const auto [whole, resumed] = stopped_and_resumed(160, 7);
  expect_same_bits(whole, resumed);
}

TEST(JournaledCrew, AJournalOfAnotherScenarioOrNoneIsRefusedByName) {
  const std::filesystem::path path = journal_path("refused");
  const scenario::Scenario s = team();
  { Journal written(path, scenario::to_yaml(s), 5, false); }
  for (const auto& [yaml, drones] : {std::pair{scenario::to_yaml(s) + "#", std::size_t{5}}, {scenario::to_yaml(s), std::size_t{6}}}) {
    try {
      Journal j(path, yaml, drones, true);
      ADD_FAILURE() << "resumed a journal of another run";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path.string() + ": the journal of another scenario"), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove(path);
  EXPECT_THROW(Journal(path, scenario::to_yaml(s), 5, true), std::runtime_error);
}

TEST(JournaledCrew, AReplayThatAsksForOtherAnswersThanTheJournalHoldsStops) {
  const std::filesystem::path path = journal_path("mismatch");
  const scenario::Scenario s = team();
  {
    Journal written(path, scenario::to_yaml(s), 5, false);
    written.append({.kind = JournalRecord::Kind::set_points, .step = 5, .beacons = {}, .set_points = std::vector<std::optional<agent::SetPoint>>(5)});
  }
  Simulation sim(s);
  AgentsCrew drones(sim);
  Journal journal(path, scenario::to_yaml(s), sim.size(), true);
  JournaledCrew journaled(drones, journal);
  sim.set_remote_crew(&journaled);
  try {
    for (int k = 0; k < 20; ++k) sim.step();
    ADD_FAILURE() << "replayed a journal that does not fit the run";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("holds the set-points of step 5, the replay asks for the beacons of step 0"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace voroswarm::sim
