#pragma once
// A world that can die and resume. Given the scenario and its seed, a simulation is determined by
// the answers its crew gives (the drones' beacons and set-points, or their silence): so a crew
// that writes every answer to a journal as it passes it on lets a world started again rebuild the
// dead one's state exactly, by replaying the journal, and then carry on with the drones where
// they were. Its outputs are then those of a run that never stopped.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "voroswarm/sim/remote_crew.hpp"

namespace voroswarm::sim {

/// One answer round as the journal keeps it: every slot's beacon, or every slot's set-point, of one step.
struct JournalRecord {
  enum class Kind : std::uint8_t { beacons = 1, set_points = 2 };
  Kind kind = Kind::beacons;
  std::int64_t step = 0;
  std::vector<std::optional<agent::Beacon>> beacons;        ///< by slot, for Kind::beacons
  std::vector<std::optional<agent::SetPoint>> set_points;   ///< by slot, for Kind::set_points
};

/// The journal file of a run of `drones` drones whose scenario (resolved YAML) is `scenario_yaml`.
class Journal {
 public:
  /// A new journal at path (replacing any), or with resume the one there: its records are read
  /// back (a last record cut short by the writer's death is dropped) and new ones follow them.
  /// Throws std::runtime_error naming the file when it is missing, of another scenario or team
  /// size, or not a journal.
  Journal(const std::filesystem::path& path, const std::string& scenario_yaml, std::size_t drones, bool resume);
  /// The records read back (empty for a new journal).
  std::vector<JournalRecord>& read_back() { return read_back_; }
  /// Appends and flushes one record: on disk before the world acts on it.
  void append(const JournalRecord& record);
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::size_t drones_;
  std::ofstream out_;
  std::vector<JournalRecord> read_back_;
  std::string buffer_;
};

class JournaledCrew final : public RemoteCrew {
 public:
  /// Replays the journal's records read back first: while it does, the calls are answered from
  /// them and nothing reaches `live` (the drones heard all of that from the world that died).
  /// From the first call past them on, every call goes to `live` and each answer is journaled.
  /// Both must outlive this. A replay that asks for other answers than the journal holds (another
  /// build, say) throws std::runtime_error.
  JournaledCrew(RemoteCrew& live, Journal& journal);

  /// Still answering from the journal.
  bool replaying() const { return next_ < journal_.read_back().size(); }

  void measure(std::size_t slot, const agent::Measurement& measurement) override;
  void see_obstacles(std::size_t slot, std::span<const agent::Obstacle> obstacles) override;
  void update_belief(std::size_t slot, const agent::DensityBelief& belief) override;
  void see(std::size_t slot, std::span<const perception::Detection> detections) override;
  void sensed(std::int64_t step, double now_s, std::span<const std::uint8_t> in_mission) override;
  void receive(std::size_t slot, const agent::Beacon& beacon) override;
  void beacons(std::int64_t step, double now_s, std::span<const std::uint8_t> in_mission,
               std::vector<std::optional<agent::Beacon>>& out) override;
  void tick(std::int64_t step, double now_s, std::span<const std::uint8_t> in_mission,
            std::vector<std::optional<agent::SetPoint>>& out) override;

 private:
  /// The next record, which must be of `kind` at `step`.
  JournalRecord& replayed(JournalRecord::Kind kind, std::int64_t step);

  RemoteCrew& live_;
  Journal& journal_;
  std::size_t next_ = 0;
  JournalRecord record_;  // the live answer being journaled
};

}  // namespace voroswarm::sim
