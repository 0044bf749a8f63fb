#pragma once
// The ground z = 0 under a rigid body, in the z-down frame of rigid_body.hpp (the ground is
// x_I.z = 0, the air x_I.z < 0). A body that reaches it stops there: no penetration, the
// vertical velocity and the spin vanish, and the legs set it level, heading kept. While it
// rests, the ground carries whatever the thrust leaves of the weight (the normal force N) and
// holds it by Coulomb friction: it stays put while the horizontal force is within μN and
// slides against μN otherwise. It lifts off once the thrust exceeds the weight.
#include <Eigen/Core>

#include "voroswarm/vehicle/rigid_body.hpp"

namespace voroswarm::vehicle {

struct GroundContactParams {
  double friction_coefficient = 0.5;  ///< μ, static and sliding [-]

  /// Throws std::invalid_argument naming the field unless μ >= 0.
  void validate() const;
};

/// The body as it comes to rest on touching the ground: at z = 0, level with its heading, no
/// vertical velocity, no spin. Its horizontal velocity is kept (friction takes it).
RigidBodyState touch_down(const RigidBodyState& s);

/// The net upward force on a body resting on the ground: thrust minus weight plus vertical
/// drag [N]. Positive means the body lifts off.
double lift_N(const RigidBodyParams& p, const RigidBodyState& s, const Wrench& u, const Eigen::Vector3d& wind_I);

/// One step of dt_s of a body resting on the ground (level, lift <= 0): it slides by
/// friction or stays; the attitude and height do not change.
RigidBodyState ground_step(const RigidBodyParams& p, const GroundContactParams& ground, const RigidBodyState& s,
                           const Wrench& u, const Eigen::Vector3d& wind_I, double dt_s);

}  // namespace voroswarm::vehicle
