#pragma once
// What one drone tells its neighbours (thesis 3.2.2): its id, where it believes it is (altitude
// included), how fast it means to fly, and when it said so; in a cluster, also the freshest news of its cluster's
// virtual agent (thesis 4.2.5); with perception, its latest sighting of the target (thesis 4.1.4:
// "each vehicle broadcasts its observation, sensor pose and LoS angles, to its neighbors"). The
// only message between agents; every transport carries it.
#include <cstdint>
#include <limits>

#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::agent {

/// A drone's identity on the radio: any non-negative number, unique in the team.
using AgentId = std::int32_t;

/// The stamp of a beacon that carries no news of a virtual agent.
inline constexpr double kNoPsiNews = -std::numeric_limits<double>::infinity();
/// The capture time of a beacon that carries no sighting.
inline constexpr double kNoSighting = -std::numeric_limits<double>::infinity();

struct Beacon {
  // What every receiver reads comes first, within 64 bytes: one cache line where the beacon starts
  // one.
  AgentId sender_id = 0;    ///< who sent it
  double sent_s = 0.0;      ///< send time [s]
  Vec2 p_W = Vec2::Zero();  ///< the sender's own position estimate, world frame [m]
  Vec2 v_W = Vec2::Zero();  ///< the horizontal velocity the sender last commanded itself [m/s]
  /// The sender's altitude estimate, ENU z [m]: with p_W its position in 3-D, what a drone on the
  /// hemisphere needs of its neighbours (thesis 5.3).
  double altitude_m = 0.0;
  /// In a cluster: its virtual agent ψ_k as the sender last heard it, and when the cluster's
  /// leader set it (−∞: no news) [m, s]. The cluster is the sender's id's (FormationConfig).
  double psi_stamp_s = kNoPsiNews;
  Vec2 psi_W = Vec2::Zero();
  /// With perception: where the sender's camera was and the azimuth and elevation of the target
  /// it saw, and when (kNoSighting: none) [m, rad, s] (eq. 4.5).
  Vec3 seen_from_W = Vec3::Zero();
  double seen_azimuth_rad = 0.0, seen_elevation_rad = 0.0;
  double seen_s = kNoSighting;
};

}  // namespace voroswarm::agent
