#pragma once
// What one drone tells its neighbours (thesis 3.2.2): its id, where it believes it is, how fast it
// means to fly, and when it said so. The only message between agents; every transport carries it.
#include <cstdint>

#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::agent {

/// A drone's identity on the radio: any non-negative number, unique in the team.
using AgentId = std::int32_t;

struct Beacon {
  AgentId sender_id = 0;    ///< who sent it
  Vec2 p_W = Vec2::Zero();  ///< the sender's own position estimate, world frame [m]
  Vec2 v_W = Vec2::Zero();  ///< the horizontal velocity the sender last commanded itself [m/s]
  double sent_s = 0.0;      ///< send time [s]
};

}  // namespace voroswarm::agent
