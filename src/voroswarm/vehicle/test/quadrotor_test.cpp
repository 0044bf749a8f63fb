#include "voroswarm/vehicle/quadrotor.hpp"

#include <gtest/gtest.h>

#include "voroswarm/vehicle/test/counting_allocator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>


namespace voroswarm::vehicle {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(RotorAllocation, InverseIsExactAndSaturationKeepsPriorities) {
  const RotorGeometry g;
  const Eigen::Matrix4d A = allocation_matrix(g);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    const double f = 10.0 + 5.0 * u(rng);
    const Eigen::Vector3d M(0.5 * u(rng), 0.5 * u(rng), 0.05 * u(rng));
    const Vec4 thrusts = rotor_thrusts(g, f, M);
    Eigen::Vector4d wrench = A * thrusts;
    EXPECT_NEAR((wrench - Eigen::Vector4d(f, M.x(), M.y(), M.z())).norm(), 0.0, 1e-12);
    EXPECT_NEAR((A.inverse() * wrench - thrusts).norm(), 0.0, 1e-12);  // A⁻¹ A = I
    // Saturated: within limits always; exact when feasible; roll/pitch kept when they fit alone.
    const Eigen::Vector3d big(2.0 * u(rng), 2.0 * u(rng), 0.5 * u(rng));
    const Vec4 s = saturated_rotor_thrusts(g, 4.0 * g.max_thrust_N * (0.5 + 0.5 * u(rng)), big);
    EXPECT_GE(s.minCoeff(), g.min_thrust_N - 1e-12);
    EXPECT_LE(s.maxCoeff(), g.max_thrust_N + 1e-12);
    const Vec4 tilt = rotor_thrusts(g, 0.0, {big.x(), big.y(), 0.0});
    if (tilt.maxCoeff() - tilt.minCoeff() <= g.max_thrust_N - g.min_thrust_N) {
      wrench = A * s;
      EXPECT_NEAR(wrench(1), big.x(), 1e-9);
      EXPECT_NEAR(wrench(2), big.y(), 1e-9);
    }
  }
  // A yaw demand far beyond the rotors' reach gives way; thrust and roll/pitch do not.
  const Vec4 yaw_heavy = saturated_rotor_thrusts(g, 16.0, {0.2, -0.1, 5.0});
  const Eigen::Vector4d got = A * yaw_heavy;
  EXPECT_NEAR(got(0), 16.0, 1e-9);
  EXPECT_NEAR(got(1), 0.2, 1e-9);
  EXPECT_NEAR(got(2), -0.1, 1e-9);
  EXPECT_GT(got(3), 0.0);
  EXPECT_LT(got(3), 5.0);
  const Vec4 feasible = saturated_rotor_thrusts(g, 12.0, {0.1, -0.1, 0.01});
  EXPECT_NEAR((feasible - rotor_thrusts(g, 12.0, {0.1, -0.1, 0.01})).norm(), 0.0, 1e-15);
}

TEST(RigidBody, HoverIsAnEquilibriumWithTheExactHoverThrust) {
  const RigidBodyParams p;
  RigidBodyState s;
  s.x_I = {1, 2, -10};
  const Wrench hover{p.mass_kg * p.gravity_m_s2, Eigen::Vector3d::Zero()};
  for (int k = 0; k < 10000; ++k) s = rk4_step(p, s, hover, Eigen::Vector3d::Zero(), 1e-3);
  EXPECT_LT((s.x_I - Eigen::Vector3d(1, 2, -10)).norm(), 1e-12);
  EXPECT_LT(s.v_I.norm(), 1e-13);
  EXPECT_LT((s.R_IB - Mat3::Identity()).norm(), 1e-15);
  // The controller asks for exactly that, and each rotor carries a quarter of the weight.
  GeometricController c(p, GeometricControllerGains{});
  TrackingReference ref;
  ref.x_I = s.x_I;
  const Wrench u = c.update(s, ref, 0.01);
  EXPECT_NEAR(u.thrust_N, p.mass_kg * p.gravity_m_s2, 1e-9);
  EXPECT_LT(u.moment_B.norm(), 1e-9);
  const Vec4 rotors = rotor_thrusts(RotorGeometry{}, u.thrust_N, u.moment_B);
  EXPECT_NEAR((rotors - Vec4::Constant(p.mass_kg * p.gravity_m_s2 / 4)).norm(), 0.0, 1e-9);
}

// Error of RK4 after `duration` in two closed-form cases, for a step dt:
//   torque-free axisymmetric body, J = diag(a, a, c): Ω₃ constant and (Ω₁, Ω₂) turning at
//   λ = (c − a) Ω₃ / a; and a constant roll rate ω with constant thrust f, where R = Rx(ωt) and
//   x(t) = ½gt² e₃ − (f/m)(0, (sin ωt/ω − t)/ω, (1 − cos ωt)/ω²).
std::pair<double, double> rk4_errors(double dt) {
  RigidBodyParams p;
  p.inertia_kg_m2 = {0.02, 0.02, 0.05};
  const double duration = 2.0, W3 = 3.0, W_perp = 1.5;
  RigidBodyState spin;
  spin.Omega_B = {W_perp, 0, W3};
  RigidBodyState roll;
  const double w = 2.0, f = 20.0;
  roll.Omega_B = {w, 0, 0};
  const Wrench thrust{f, Eigen::Vector3d::Zero()};
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k < steps; ++k) {
    spin = rk4_step(p, spin, Wrench{}, Eigen::Vector3d::Zero(), dt);
    roll = rk4_step(p, roll, thrust, Eigen::Vector3d::Zero(), dt);
  }
  const double lambda = (0.05 - 0.02) * W3 / 0.02, T = duration;
  const Eigen::Vector3d Omega_exact(W_perp * std::cos(lambda * T), W_perp * std::sin(lambda * T), W3);
  const Eigen::Vector3d x_exact =
      0.5 * p.gravity_m_s2 * T * T * Eigen::Vector3d::UnitZ() -
      (f / p.mass_kg) * Eigen::Vector3d(0, (std::sin(w * T) / w - T) / w, (1 - std::cos(w * T)) / (w * w));
  return {(spin.Omega_B - Omega_exact).norm(), (roll.x_I - x_exact).norm()};
}

TEST(RigidBody, Rk4ConvergesAtFourthOrder) {
  const auto [spin_a, roll_a] = rk4_errors(0.04);
  const auto [spin_b, roll_b] = rk4_errors(0.02);
  const auto [spin_c, roll_c] = rk4_errors(0.01);
  // Observed order log₂(e(h) / e(h/2)) on two halvings.
  for (const double order : {std::log2(spin_a / spin_b), std::log2(spin_b / spin_c), std::log2(roll_a / roll_b),
                             std::log2(roll_b / roll_c)}) {
    EXPECT_GT(order, 3.8);
    EXPECT_LT(order, 4.3);
  }
}

TEST(Heading, WrapsIntoTheHalfOpenIntervalAndTurnsTheShortWay) {
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(-7.0), -7.0 + 2 * kPi, 1e-15);
  EXPECT_NEAR(wrap_angle(1e3), std::remainder(1e3, 2 * kPi), 1e-12);
  HeadingPid pid(HeadingPidGains{});
  // From 170° to −170°: 20° to the left, not 340° to the right.
  EXPECT_GT(pid.update(-170 * kPi / 180, 170 * kPi / 180, 0.01), 0.0);
}

QuadrotorConfig default_quadrotor() {
  QuadrotorConfig c;
  c.limits.max_speed_m_s = 8.0;
  return c;
}

TEST(Quadrotor, HoldsHoverAndFliesAVelocityCommandInEnu) {
  Quadrotor q(default_quadrotor(), Vec3(5, -3, 10), 0.3);
  for (int k = 0; k < 2000; ++k) q.step(0.002);  // 4 s of hover
  EXPECT_LT((q.state().p_W - Vec3(5, -3, 10)).norm(), 1e-9);
  q.set_velocity_reference(Vec3(1.0, 0.5, 0.2));  // east, north and up
  for (int k = 0; k < 5000; ++k) q.step(0.002);   // 10 s
  EXPECT_LT((q.state().v_W - Vec3(1.0, 0.5, 0.2)).norm(), 1e-3);
  EXPECT_GT(q.state().p_W.z(), 10.0 + 0.2 * 8.0);  // climbing in ENU means z grows
  // Heading from the quaternion: kept at 0.3 rad throughout.
  EXPECT_NEAR(yaw_of(q.state().q_WB.toRotationMatrix()), 0.3, 1e-3);
  EXPECT_NEAR(q.state().rotor_thrust_N.sum(), 1.5 * 9.81, 1e-3);
}

TEST(Quadrotor, TurnsToAHeadingAcrossThePiBoundary) {
  Quadrotor q(default_quadrotor(), Vec3(0, 0, 10), 170 * kPi / 180);
  q.set_heading_reference(-170 * kPi / 180);
  double largest_turn = 0;
  for (int k = 0; k < 5000; ++k) {
    q.step(0.002);
    largest_turn = std::max(largest_turn, std::abs(wrap_angle(yaw_of(q.state().q_WB.toRotationMatrix()) - 170 * kPi / 180)));
  }
  EXPECT_NEAR(wrap_angle(yaw_of(q.state().q_WB.toRotationMatrix()) + 170 * kPi / 180), 0.0, 1e-3);
  EXPECT_LT(largest_turn, 21 * kPi / 180);  // the short way: 20°, never round through 0
}

TEST(Quadrotor, RespectsRotorLimitsAndTheSpeedCapUnderAHugeCommand) {
  QuadrotorConfig c = default_quadrotor();
  c.limits.max_speed_m_s = 2.0;
  Quadrotor q(c, Vec3(0, 0, 10), 0.0);
  q.set_velocity_reference(Vec3(100, -50, 0));
  double top_speed = 0;
  for (int k = 0; k < 5000; ++k) {
    q.step(0.002);
    top_speed = std::max(top_speed, q.state().v_W.head<2>().norm());
    ASSERT_LE(q.state().rotor_thrust_N.maxCoeff(), c.rotors.max_thrust_N + 1e-12);
    ASSERT_GE(q.state().rotor_thrust_N.minCoeff(), c.rotors.min_thrust_N - 1e-12);
  }
  // The cap holds for the vehicle, not only for its reference.
  EXPECT_LT(top_speed, 2.0 * 1.05);
  EXPECT_NEAR(q.state().v_W.head<2>().norm(), 2.0, 0.02);
}

TEST(Quadrotor, AStepDoesNotAllocate) {
  Quadrotor q(default_quadrotor(), Vec3(0, 0, 10), 0.0);
  q.set_velocity_reference(Vec3(1, 1, 0));
  q.set_wind(Vec3(2, 0, 0));
  const long before = voroswarm::testing::g_allocations.load();
  for (int k = 0; k < 1000; ++k) q.step(0.002);
  EXPECT_EQ(voroswarm::testing::g_allocations.load(), before);
}


// Steady hover in a constant wind with linear drag c_d, which the controller does not model.
// Without the integral term the position error settles where the spring k_x balances the drag:
// e = c_d w / k_x. The integral term removes it; clamped below the drag force it leaves
// (c_d w − limit) / k_x (anti-windup holds it at the limit instead of winding up).
double wind_offset(double k_I, double integral_limit_N) {
  QuadrotorConfig c = default_quadrotor();
  c.body.drag_N_s_m = 0.5;
  c.gains.k_I = k_I;
  c.gains.integral_limit_N = integral_limit_N;
  Quadrotor q(c, Vec3(0, 0, 10), 0.0);
  q.set_wind(Vec3(4.0, 0, 0));  // 0.5 N·s/m × 4 m/s = 2 N downwind
  for (int k = 0; k < 30000; ++k) q.step(0.002);  // 60 s
  return q.state().p_W.x();
}

TEST(Quadrotor, IntegralTermRemovesTheWindOffsetWithinItsLimit) {
  const QuadrotorConfig c = default_quadrotor();
  EXPECT_NEAR(wind_offset(0.0, 0.0), 2.0 / c.gains.k_x, 2e-3);
  EXPECT_NEAR(wind_offset(4.0, 5.0), 0.0, 1e-3);
  EXPECT_NEAR(wind_offset(4.0, 1.0), (2.0 - 1.0) / c.gains.k_x, 2e-3);
}


double tilt_rad(const VehicleState& v) { return std::acos(std::clamp((v.q_WB * Vec3::UnitZ()).z(), -1.0, 1.0)); }

// Coulomb friction in closed form: a body at rest on the ground under a horizontal force F
// (here drag in a wind, F = c_d w) stays while F <= μN and otherwise slides with
// acceleration (F − μN) / m, N = m g − f.
TEST(GroundContact, StaticAndSlidingFrictionMatchCoulomb) {
  RigidBodyParams body;
  body.drag_N_s_m = 0.5;
  GroundContactParams ground;
  ground.friction_coefficient = 0.2;
  Wrench u;
  u.thrust_N = 10.0;  // N = 1.5 × 9.81 − 10 = 4.715 N, μN = 0.943 N
  const double mu_N = 0.2 * (1.5 * 9.81 - 10.0);
  RigidBodyState s;
  const RigidBodyState held = ground_step(body, ground, s, u, Eigen::Vector3d(1.8, 0, 0), 0.01);  // F = 0.9 N
  EXPECT_EQ(held.v_I, Eigen::Vector3d::Zero());
  EXPECT_EQ(held.x_I, Eigen::Vector3d::Zero());
  RigidBodyState sliding = s;
  const double dt = 1e-4;
  for (int k = 0; k < 100; ++k) sliding = ground_step(body, ground, sliding, u, Eigen::Vector3d(0, 4.0, 0), dt);  // F = 2 N
  // Over 10 ms the drag changes by c_d Δv ≈ 0.5 × 0.0071 N: the acceleration is (F − μN)/m to 0.3 %.
  EXPECT_NEAR(sliding.v_I.y() / (100 * dt), (2.0 - mu_N) / 1.5, 3e-3 * (2.0 - mu_N) / 1.5);
  EXPECT_EQ(sliding.v_I.x(), 0.0);
  EXPECT_EQ(sliding.x_I.z(), 0.0);
  // Left to itself, sliding friction stops the body and never pushes it back.
  RigidBodyState coasting = sliding;
  for (int k = 0; k < 1000; ++k) coasting = ground_step(body, ground, coasting, u, Eigen::Vector3d::Zero(), 0.002);
  EXPECT_EQ(coasting.v_I, Eigen::Vector3d::Zero());
  EXPECT_GE(coasting.x_I.y(), sliding.x_I.y());
}

TEST(GroundContact, TouchdownSetsTheBodyLevelWithItsHeading) {
  RigidBodyState s;
  s.x_I = Eigen::Vector3d(3, 4, 0.01);
  s.v_I = Eigen::Vector3d(1, 0, 2);
  s.Omega_B = Eigen::Vector3d(1, 2, 3);
  // Yawed by 0.7 rad, then rolled over by 170°: upside down, heading still defined.
  s.R_IB = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
           Eigen::AngleAxisd(170 * kPi / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const RigidBodyState t = touch_down(s);
  EXPECT_EQ(t.x_I, Eigen::Vector3d(3, 4, 0));
  EXPECT_EQ(t.v_I, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(t.Omega_B, Eigen::Vector3d::Zero());
  EXPECT_NEAR((t.R_IB * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  // 170° about y flips x into −x: the heading of the body's x axis is 0.7 + π.
  EXPECT_NEAR(std::abs(wrap_angle(std::atan2(t.R_IB(1, 0), t.R_IB(0, 0)) - (0.7 + kPi))), 0.0, 1e-9);
}

// A landing in a gusty crosswind, a rest, and a take-off: level and idle on the ground, held by
// friction, and lifted off smoothly, the climb never faster than commanded.
TEST(Quadrotor, LandsLevelDisarmsAndTakesOffWithoutAJump) {
  QuadrotorConfig c = default_quadrotor();
  c.body.drag_N_s_m = 0.3;
  c.gains.k_I = 1.0;
  c.gains.integral_limit_N = 3.0;
  Quadrotor q(c, Vec3(0, 0, 3), 0.4);
  std::mt19937 rng(5);
  std::normal_distribution<double> gust(0.0, 0.5);
  auto fly = [&](const Vec3& command, int steps, auto&& check) {
    q.set_velocity_reference(command);
    for (int k = 0; k < steps; ++k) {
      q.set_wind(Vec3(1.5 + gust(rng), 0.5 + gust(rng), 0.0));
      q.step(0.002);
      check(q.state());
    }
  };
  fly(Vec3(0.3, 0, -1.0), 3000, [](const VehicleState&) {});  // 6 s down from 3 m, drifting east
  ASSERT_TRUE(q.state().landed);
  const Vec3 resting = q.state().p_W;
  EXPECT_EQ(resting.z(), 0.0);
  fly(Vec3(0.3, 0, -1.0), 5000, [&](const VehicleState& v) {  // 10 s on the ground, still told to descend
    ASSERT_TRUE(v.landed);
    ASSERT_EQ(v.p_W, resting);  // μN ≈ 7 N against a drag under 1 N: friction holds
    ASSERT_LT(tilt_rad(v), 5 * kPi / 180);
    ASSERT_EQ(v.rotor_thrust_N, Eigen::Vector4d::Constant(c.rotors.min_thrust_N));
  });
  double fastest_climb = 0, lift_off_speed = 0;
  bool lifted = false;
  fly(Vec3(0, 0, 1.0), 3000, [&](const VehicleState& v) {  // 6 s of climb at 1 m/s
    ASSERT_FALSE(v.landed);
    ASSERT_GE(v.p_W.z(), 0.0);
    fastest_climb = std::max(fastest_climb, v.v_W.z());
    if (!lifted && v.p_W.z() > 0) lifted = true, lift_off_speed = v.v_W.z();
  });
  EXPECT_TRUE(lifted);
  EXPECT_LT(lift_off_speed, 0.05);   // leaves the ground at walking pace, no hop
  EXPECT_LT(fastest_climb, 1.0 * 1.05);     // and never climbs faster than commanded
  EXPECT_NEAR(q.state().p_W.z(), 6.0 - (0.3 + 0.15), 0.05);  // 6 s at 1 m/s, behind by the lag τ + τ_a
  EXPECT_LT((q.state().p_W.head<2>() - resting.head<2>()).norm(), 0.3);  // straight up, despite the wind
}

TEST(Quadrotor, StartsLandedOnTheGroundAndRefusesToStartBelowIt) {
  Quadrotor q(default_quadrotor(), Vec3(1, 2, 0), 0.0);
  EXPECT_TRUE(q.state().landed);
  EXPECT_EQ(q.state().rotor_thrust_N.sum(), 0.0);
  for (int k = 0; k < 500; ++k) q.step(0.002);
  EXPECT_EQ(q.state().p_W, Vec3(1, 2, 0));
  EXPECT_THROW(Quadrotor(default_quadrotor(), Vec3(0, 0, -0.1), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace voroswarm::vehicle
