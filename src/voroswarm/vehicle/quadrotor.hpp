#pragma once
// The quadrotor as a simulator vehicle: reference governor → heading PID → geometric SE(3)
// controller → saturated rotor allocation → rigid body, RK4. Frames: the world W is ENU (z up)
// and the body frame FLU; the dynamics and controller are written z-down, as in the thesis and
// Lee et al. The one conversion T = diag(1, −1, −1) (a rotation by π about x, its own inverse)
// happens here and only here: x_I = T p_W, v_I = T v_W, R_IB = T R_WB T.
// The flight controller sees the true state (the low-level loop's estimator is not modelled);
// the coverage layer above sees only its noisy estimate.
//
// The ground is the plane z = 0 (ground_contact.hpp). The flight stack has a landed state, as
// real ones do: a vehicle that rests on the ground and is not asked to climb is disarmed, its
// rotors idle at their least thrust and its controllers are reset; a velocity command with an
// upward part arms it, and it takes off from where it stands once its thrust exceeds its weight.
#include <cstdint>

#include "voroswarm/vehicle/geometric_controller.hpp"
#include "voroswarm/vehicle/ground_contact.hpp"
#include "voroswarm/vehicle/heading_controller.hpp"
#include "voroswarm/vehicle/reference_governor.hpp"
#include "voroswarm/vehicle/rigid_body.hpp"
#include "voroswarm/vehicle/vehicle.hpp"

namespace voroswarm::vehicle {

struct QuadrotorConfig {
  RigidBodyParams body;
  RotorGeometry rotors;
  GeometricControllerGains gains;
  ReferenceLimits limits;
  HeadingPidGains heading;
  GroundContactParams ground;
  std::int64_t controller_period_steps = 5;  ///< physics steps per controller update (500 Hz / 100 Hz)

  /// Throws std::invalid_argument naming the field; also when the rotors cannot lift the vehicle.
  void validate() const;
};

class Quadrotor final : public Vehicle {
 public:
  /// At rest at p_W with heading yaw_W_rad: hovering, rotors at hover thrust, above the
  /// ground; landed and disarmed on it (p_W.z() = 0). Throws std::invalid_argument below it.
  Quadrotor(const QuadrotorConfig& config, const Vec3& p_W, double yaw_W_rad);

  void set_velocity_reference(const Vec3& v_W) override { velocity_command_W_ = v_W; }
  void set_heading_reference(double yaw_W_rad) override { yaw_target_W_ = yaw_W_rad; }
  void set_wind(const Vec3& wind_W) override { wind_W_ = wind_W; }
  void step(double dt_s) override;
  const VehicleState& state() const override { return state_; }

  const GeometricController& controller() const { return controller_; }

 private:
  void control(double dt_s);
  void arm();
  void disarm();
  void publish();

  QuadrotorConfig config_;
  Eigen::Matrix4d allocation_;  // (2.11), fixed by the rotor geometry
  RigidBodyState body_;
  GeometricController controller_;
  ReferenceGovernor governor_;
  HeadingPid heading_pid_;
  Vec3 velocity_command_W_ = Vec3::Zero(), wind_W_ = Vec3::Zero();
  double yaw_target_W_ = 0.0, yaw_reference_W_ = 0.0;
  Wrench wrench_;
  Eigen::Vector4d rotor_thrust_N_ = Eigen::Vector4d::Zero();
  std::int64_t steps_ = 0;
  bool on_ground_ = false, armed_ = true;
  VehicleState state_;
};

/// Yaw of a body-to-world rotation: the heading of its x axis in the world's x–y plane [rad].
double yaw_of(const Mat3& R_WB);

}  // namespace voroswarm::vehicle
