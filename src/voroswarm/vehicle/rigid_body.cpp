#include "voroswarm/vehicle/rigid_body.hpp"

#include <stdexcept>
#include <string>

#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::vehicle {

void RigidBodyParams::validate() const {
  if (!(mass_kg > 0.0)) throw std::invalid_argument("vehicle.mass: expected > 0, got " + format_number(mass_kg));
  if (!(inertia_kg_m2.minCoeff() > 0.0)) throw std::invalid_argument("vehicle.inertia: expected three values > 0");
  if (!(drag_N_s_m >= 0.0)) throw std::invalid_argument("vehicle.drag: expected >= 0, got " + format_number(drag_N_s_m));
}

RigidBodyRate rigid_body_rate(const RigidBodyParams& p, const RigidBodyState& s, const Wrench& u,
                              const Eigen::Vector3d& wind_I) {
  const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d& J = p.inertia_kg_m2;
  RigidBodyRate r;
  r.x_dot = s.v_I;                                                                      // (2.12)
  r.v_dot = p.gravity_m_s2 * e3 - (u.thrust_N / p.mass_kg) * (s.R_IB * e3) -
            (p.drag_N_s_m / p.mass_kg) * (s.v_I - wind_I);                              // (2.13)
  r.R_dot = s.R_IB * hat(s.Omega_B);                                                    // (2.14)
  r.Omega_dot = (u.moment_B - s.Omega_B.cross(J.cwiseProduct(s.Omega_B))).cwiseQuotient(J);  // (2.15)
  return r;
}

RigidBodyState rk4_step(const RigidBodyParams& p, const RigidBodyState& s, const Wrench& u,
                        const Eigen::Vector3d& wind_I, double dt_s) {
  auto advanced = [&](const RigidBodyRate& k, double h) {
    RigidBodyState t;
    t.x_I = s.x_I + h * k.x_dot;
    t.v_I = s.v_I + h * k.v_dot;
    t.R_IB = s.R_IB + h * k.R_dot;
    t.Omega_B = s.Omega_B + h * k.Omega_dot;
    return t;
  };
  const RigidBodyRate k1 = rigid_body_rate(p, s, u, wind_I);
  const RigidBodyRate k2 = rigid_body_rate(p, advanced(k1, 0.5 * dt_s), u, wind_I);
  const RigidBodyRate k3 = rigid_body_rate(p, advanced(k2, 0.5 * dt_s), u, wind_I);
  const RigidBodyRate k4 = rigid_body_rate(p, advanced(k3, dt_s), u, wind_I);
  const double w = dt_s / 6.0;
  RigidBodyState out;
  out.x_I = s.x_I + w * (k1.x_dot + 2.0 * k2.x_dot + 2.0 * k3.x_dot + k4.x_dot);
  out.v_I = s.v_I + w * (k1.v_dot + 2.0 * k2.v_dot + 2.0 * k3.v_dot + k4.v_dot);
  out.R_IB = project_to_so3(s.R_IB + w * (k1.R_dot + 2.0 * k2.R_dot + 2.0 * k3.R_dot + k4.R_dot));
  out.Omega_B = s.Omega_B + w * (k1.Omega_dot + 2.0 * k2.Omega_dot + 2.0 * k3.Omega_dot + k4.Omega_dot);
  return out;
}

}  // namespace voroswarm::vehicle
