#include "voroswarm/vehicle/rotor_allocation.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::vehicle {

void RotorGeometry::validate() const {
  if (!(arm_length_m > 0.0)) throw std::invalid_argument("vehicle.arm_length: expected > 0, got " + format_number(arm_length_m));
  if (!(thrust_to_torque_m > 0.0))
    throw std::invalid_argument("vehicle.thrust_to_torque: expected > 0, got " + format_number(thrust_to_torque_m));
  if (!(min_thrust_N >= 0.0 && max_thrust_N > min_thrust_N))
    throw std::invalid_argument("vehicle.max_rotor_thrust: expected 0 <= min_rotor_thrust < max_rotor_thrust");
}

Eigen::Matrix4d allocation_matrix(const RotorGeometry& g) {
  const double d = g.arm_length_m, c = g.thrust_to_torque_m;
  Eigen::Matrix4d A;
  A << 1, 1, 1, 1,  //
      0, -d, 0, d,  //
      d, 0, -d, 0,  //
      -c, c, -c, c;
  return A;
}

Vec4 rotor_thrusts(const RotorGeometry& g, double thrust_N, const Eigen::Vector3d& M) {
  // A⁻¹ in closed form: rotors 1, 3 carry M₂ and rotors 2, 4 carry M₁, all share f and M₃.
  const double d = g.arm_length_m, c = g.thrust_to_torque_m;
  const double f = thrust_N / 4.0, yaw = M.z() / (4.0 * c);
  return Vec4(f + M.y() / (2.0 * d) - yaw, f - M.x() / (2.0 * d) + yaw, f - M.y() / (2.0 * d) - yaw, f + M.x() / (2.0 * d) + yaw);
}

Vec4 saturated_rotor_thrusts(const RotorGeometry& g, double thrust_N, const Eigen::Vector3d& M) {
  const Vec4 exact = rotor_thrusts(g, thrust_N, M);
  const double lo = g.min_thrust_N, hi = g.max_thrust_N, band = hi - lo;
  if (exact.minCoeff() >= lo && exact.maxCoeff() <= hi) return exact;
  Vec4 tilt = rotor_thrusts(g, 0.0, Eigen::Vector3d(M.x(), M.y(), 0.0));
  const Vec4 yaw = rotor_thrusts(g, 0.0, Eigen::Vector3d(0.0, 0.0, M.z()));
  const auto spread = [](const Vec4& v) { return v.maxCoeff() - v.minCoeff(); };
  if (spread(tilt) > band) tilt *= band / spread(tilt);
  // Collective: as close to f/4 as the band left by roll and pitch allows.
  const double lowest = lo - tilt.minCoeff(), highest = std::max(lowest, hi - tilt.maxCoeff());
  const double collective = std::clamp(thrust_N / 4.0, lowest, highest);
  // Yaw: the largest share s in [0, 1] that still fits, by bisection (the constraint is convex in s).
  auto fits = [&](double share) {
    const Vec4 t = (tilt + share * yaw).array() + collective;
    return t.minCoeff() >= lo && t.maxCoeff() <= hi;
  };
  double s = 1.0;
  if (!fits(1.0)) {
    double ok = 0.0, bad = 1.0;
    for (int k = 0; k < 40; ++k) {
      const double mid = 0.5 * (ok + bad);
      (fits(mid) ? ok : bad) = mid;
    }
    s = ok;
  }
  return ((tilt + s * yaw).array() + collective).cwiseMax(lo).cwiseMin(hi);
}

}  // namespace voroswarm::vehicle
