#include "voroswarm/vehicle/so3.hpp"

namespace voroswarm::vehicle {

Mat3 project_to_so3(const Mat3& R) {
  Mat3 P = R;
  for (int k = 0; k < 2; ++k) P = 0.5 * P * (3.0 * Mat3::Identity() - P.transpose() * P);
  return P;
}

}  // namespace voroswarm::vehicle
