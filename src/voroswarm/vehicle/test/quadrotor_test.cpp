#include "voroswarm/vehicle/quadrotor.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>
#include <random>

// Counts every heap allocation of this test binary, to check that a vehicle step makes none.
// The replacements are a matched pair (malloc/free); GCC cannot see that across a `new T`.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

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
  // The cap holds on the reference; catching up with it, the vehicle overshoots by about 10 %.
  EXPECT_LT(top_speed, 2.0 * 1.15);
  EXPECT_NEAR(q.state().v_W.head<2>().norm(), 2.0, 0.02);
}

TEST(Quadrotor, AStepDoesNotAllocate) {
  Quadrotor q(default_quadrotor(), Vec3(0, 0, 10), 0.0);
  q.set_velocity_reference(Vec3(1, 1, 0));
  q.set_wind(Vec3(2, 0, 0));
  const long before = g_allocations.load();
  for (int k = 0; k < 1000; ++k) q.step(0.002);
  EXPECT_EQ(g_allocations.load(), before);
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

}  // namespace
}  // namespace voroswarm::vehicle
