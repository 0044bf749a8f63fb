#pragma once
// The vehicle interface of the simulator: a flight stack that tracks a velocity reference from
// the coverage layer and integrates its own true state. World frame W is ENU, z up.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::vehicle {

struct VehicleState {
  Vec3 p_W = Vec3::Zero();                                    ///< position [m]
  Vec3 v_W = Vec3::Zero();                                    ///< velocity [m/s]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();   ///< attitude, body (FLU) to world
  Eigen::Vector4d rotor_thrust_N = Eigen::Vector4d::Zero();   ///< rotors 1–4; zero for kinematic models
  bool landed = false;  ///< resting on the ground with the flight stack disarmed, rotors idle
};

class Vehicle {
 public:
  virtual ~Vehicle() = default;
  /// The velocity the vehicle should fly, held until the next call [m/s].
  virtual void set_velocity_reference(const Vec3& v_W) = 0;
  /// The heading to turn to, yaw about z from x [rad]; ignored by models without attitude.
  virtual void set_heading_reference(double /*yaw_W_rad*/) {}
  /// The air velocity around the vehicle [m/s]; ignored by models without drag.
  virtual void set_wind(const Vec3& /*wind_W*/) {}
  /// Advances the true state by dt_s [s]. Never allocates.
  virtual void step(double dt_s) = 0;
  virtual const VehicleState& state() const = 0;
};

}  // namespace voroswarm::vehicle
