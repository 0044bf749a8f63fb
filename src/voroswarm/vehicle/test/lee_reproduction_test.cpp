// The numerical examples of Lee, Leok & McClamroch, "Geometric tracking control of a quadrotor
// UAV on SE(3)", CDC 2010 (and its long version, arXiv:1003.2005): their vehicle, their gains,
// their two cases, run through our controller and rigid body with no rotor limits (as theirs).
//   m = 4.34 kg, J = diag(0.0820, 0.0845, 0.1377) kg m², d = 0.315 m, c_τf = 8.004e-4 m,
//   k_x = 16 m, k_v = 5.6 m, k_R = 8.81, k_Ω = 2.54, g = 9.81 m/s².
// Published values compared against: in the flip-recovery case the initial attitude error is
// 178° (Ψ(0) ≈ 2) and "Ψ becomes less than 1 at t = 0.88 seconds" (arXiv:1003.2005, p. 7);
// both cases' figures show every error decaying to zero within a few seconds.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "voroswarm/vehicle/geometric_controller.hpp"

namespace voroswarm::vehicle {
namespace {

constexpr double kPi = std::numbers::pi;

struct LeeVehicle {
  RigidBodyParams body;
  GeometricControllerGains gains;
  LeeVehicle() {
    body.mass_kg = 4.34;
    body.inertia_kg_m2 = {0.0820, 0.0845, 0.1377};
    body.gravity_m_s2 = 9.81;
    gains.k_x = 16 * 4.34;
    gains.k_v = 5.6 * 4.34;
    gains.k_R = 8.81;
    gains.k_Omega = 2.54;
    gains.angular_acceleration_feedforward = true;  // their references are smooth
  }
};

template <class Reference, class Watch>
void fly(const LeeVehicle& v, RigidBodyState s, double duration_s, Reference&& reference, Watch&& watch) {
  GeometricController controller(v.body, v.gains);
  const double dt = 1e-3;
  for (int k = 0; k * dt < duration_s; ++k) {
    const double t = k * dt;
    const Wrench u = controller.update(s, reference(t), dt);
    watch(t, s, controller);
    s = rk4_step(v.body, s, u, Eigen::Vector3d::Zero(), dt);
  }
}

struct Recovery {
  double psi0 = -1, psi_below_one_at = -1, max_late_psi = 0, max_late_position = 0;
};

// Hover at the origin (x_d = 0, b₁d = e₁) from rest at attitude R0.
Recovery recover(const Mat3& R0) {
  const LeeVehicle v;
  RigidBodyState s;
  s.R_IB = R0;
  Recovery r;
  fly(v, s, 10.0, [](double) { return TrackingReference{}; },
      [&](double t, const RigidBodyState& state, const GeometricController& c) {
        if (t == 0) r.psi0 = c.attitude_error_function();
        if (r.psi_below_one_at < 0 && c.attitude_error_function() < 1) r.psi_below_one_at = t;
        if (t > 6) {
          r.max_late_psi = std::max(r.max_late_psi, c.attitude_error_function());
          r.max_late_position = std::max(r.max_late_position, state.x_I.norm());
        }
      });
  return r;
}

TEST(LeeCdc2010, RecoversFromAlmostUpsideDown) {
  // The CDC paper's start: R(0) = [1 0 0; 0 −0.9995 −0.0314; 0 0.0314 −0.9995], 178.2° from R_d.
  Mat3 R0;
  R0 << 1, 0, 0, 0, -0.9995, -0.0314, 0, 0.0314, -0.9995;
  const Recovery cdc = recover(R0);
  EXPECT_NEAR(cdc.psi0, 1.0 - std::cos(178.2 * kPi / 180.0), 1e-3);
  EXPECT_GT(cdc.psi_below_one_at, 0.0);
  EXPECT_LT(cdc.psi_below_one_at, 2.0);
  EXPECT_LT(cdc.max_late_psi, 1e-6);  // every error decays, as the paper's figures show
  EXPECT_LT(cdc.max_late_position, 1e-3);
  // The long version quotes Ψ(0) = 1.995, a rotation of acos(−0.995) = 174.3° about b₁, and
  // "Ψ becomes less than 1 at t = 0.88 seconds". From that start we cross at 0.915 s (the CDC
  // start takes 1.28 s); the 4 % left may come from details the paper leaves out (integrator, step).
  const double theta = std::acos(-0.995);
  R0 << 1, 0, 0, 0, std::cos(theta), -std::sin(theta), 0, std::sin(theta), std::cos(theta);
  const Recovery arxiv = recover(R0);
  EXPECT_NEAR(arxiv.psi0, 1.995, 1e-9);
  EXPECT_NEAR(arxiv.psi_below_one_at, 0.88, 0.1) << "published: Ψ < 1 at t = 0.88 s";
  EXPECT_LT(arxiv.max_late_psi, 1e-6);
}

// Case I: the elliptic helix x_d = (0.4 t, 0.4 sin πt, 0.6 cos πt), b₁d = (cos πt, sin πt, 0).
TrackingReference helix(double t) {
  TrackingReference r;
  r.x_I = {0.4 * t, 0.4 * std::sin(kPi * t), 0.6 * std::cos(kPi * t)};
  r.v_I = {0.4, 0.4 * kPi * std::cos(kPi * t), -0.6 * kPi * std::sin(kPi * t)};
  r.a_I = {0.0, -0.4 * kPi * kPi * std::sin(kPi * t), -0.6 * kPi * kPi * std::cos(kPi * t)};
  r.j_I = {0.0, -0.4 * std::pow(kPi, 3) * std::cos(kPi * t), 0.6 * std::pow(kPi, 3) * std::sin(kPi * t)};
  r.s_I = {0.0, 0.4 * std::pow(kPi, 4) * std::sin(kPi * t), 0.6 * std::pow(kPi, 4) * std::cos(kPi * t)};
  r.b1_I = {std::cos(kPi * t), std::sin(kPi * t), 0.0};
  r.b1_dot_I = {-kPi * std::sin(kPi * t), kPi * std::cos(kPi * t), 0.0};
  r.b1_ddot_I = {-kPi * kPi * std::cos(kPi * t), -kPi * kPi * std::sin(kPi * t), 0.0};
  return r;
}

// The paper's closed loop is continuous: the controller is a function of the state, evaluated by
// the ODE solver at every stage. dt = 0 tells ours there is no period (no integral, no residual).
RigidBodyState closed_loop_rk4(const LeeVehicle& v, GeometricController& c, const RigidBodyState& s, double t, double dt) {
  auto rate = [&](const RigidBodyState& x, double at) { return rigid_body_rate(v.body, x, c.update(x, helix(at), 0.0), Eigen::Vector3d::Zero()); };
  auto advanced = [&](const RigidBodyRate& k, double h) {
    RigidBodyState x = s;
    x.x_I += h * k.x_dot, x.v_I += h * k.v_dot, x.R_IB += h * k.R_dot, x.Omega_B += h * k.Omega_dot;
    return x;
  };
  const RigidBodyRate k1 = rate(s, t), k2 = rate(advanced(k1, 0.5 * dt), t + 0.5 * dt);
  const RigidBodyRate k3 = rate(advanced(k2, 0.5 * dt), t + 0.5 * dt), k4 = rate(advanced(k3, dt), t + dt);
  RigidBodyState out = s;
  out.x_I += dt / 6 * (k1.x_dot + 2 * k2.x_dot + 2 * k3.x_dot + k4.x_dot);
  out.v_I += dt / 6 * (k1.v_dot + 2 * k2.v_dot + 2 * k3.v_dot + k4.v_dot);
  out.R_IB = project_to_so3(s.R_IB + dt / 6 * (k1.R_dot + 2 * k2.R_dot + 2 * k3.R_dot + k4.R_dot));
  out.Omega_B += dt / 6 * (k1.Omega_dot + 2 * k2.Omega_dot + 2 * k3.Omega_dot + k4.Omega_dot);
  return out;
}

TEST(LeeCdc2010, TracksTheEllipticHelixWithErrorsDecayingExponentially) {
  const LeeVehicle v;
  GeometricController controller(v.body, v.gains);
  RigidBodyState s;
  const double dt = 1e-3;
  std::array<double, 10> worst{};  // the largest position error in each second of flight
  double late_attitude = 0;
  for (int k = 0; k < 10000; ++k) {
    const double t = k * dt;
    controller.update(s, helix(t), 0.0);
    if (k == 0) {
      EXPECT_NEAR(controller.position_error().norm(), 0.6, 1e-12);  // starts 0.6 m off
    }
    worst[k / 1000] = std::max(worst[k / 1000], controller.position_error().norm());
    if (t > 5) late_attitude = std::max(late_attitude, controller.attitude_error_function());
    s = closed_loop_rk4(v, controller, s, t, dt);
  }
  for (std::size_t k = 3; k < worst.size(); ++k) EXPECT_LT(worst[k], 0.3 * worst[k - 1]) << "second " << k;
  EXPECT_LT(worst[9], 1e-7);
  EXPECT_LT(late_attitude, 1e-12);
}

// Sampled at a period T with the wrench held in between (as on a flight computer), the error
// decays to what the hold leaves, which is proportional to T.
TEST(LeeCdc2010, ASampledLoopKeepsAnErrorProportionalToThePeriod) {
  const LeeVehicle v;
  auto late_error = [&](double dt) {
    GeometricController controller(v.body, v.gains);
    RigidBodyState s;
    double worst = 0;
    for (int k = 0; k * dt < 10.0; ++k) {
      const Wrench u = controller.update(s, helix(k * dt), dt);
      if (k * dt > 6) worst = std::max(worst, controller.position_error().norm());
      s = rk4_step(v.body, s, u, Eigen::Vector3d::Zero(), dt);
    }
    return worst;
  };
  const double at_1ms = late_error(1e-3), at_half_ms = late_error(5e-4);
  EXPECT_LT(at_1ms, 1e-3);
  EXPECT_NEAR(at_1ms / at_half_ms, 2.0, 0.2);
}

}  // namespace
}  // namespace voroswarm::vehicle
