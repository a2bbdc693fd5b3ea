#include "avalon/frames.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace avalon {

Matrix3 RotationFromBodyAxes(std::string_view axes) {
  if (axes.size() != 3) {
    throw std::invalid_argument("body axes '" + std::string(axes) +
                                "' must be three letters from F/A, R/L, D/U");
  }
  // Row i of R_BS is B's axis i expressed in S (R_BS = [b_x b_y b_z]ᵀ in S coordinates).
  Matrix3 R_BS;
  for (int i = 0; i < 3; ++i) {
    Vector3 axis_S = Vector3::Zero();
    switch (axes[i]) {
      case 'F':
        axis_S = Vector3::UnitX();
        break;
      case 'A':
        axis_S = -Vector3::UnitX();
        break;
      case 'R':
        axis_S = Vector3::UnitY();
        break;
      case 'L':
        axis_S = -Vector3::UnitY();
        break;
      case 'D':
        axis_S = Vector3::UnitZ();
        break;
      case 'U':
        axis_S = -Vector3::UnitZ();
        break;
      default:
        throw std::invalid_argument("body axes '" + std::string(axes) + "': '" +
                                    std::string(1, axes[i]) + "' is not one of F A R L D U");
    }
    R_BS.row(i) = axis_S.transpose();
  }
  if (std::abs(R_BS.determinant() - 1.0) > 1e-12) {
    throw std::invalid_argument("body axes '" + std::string(axes) +
                                "' do not form a right-handed set of three distinct axes");
  }
  return R_BS;
}

Matrix3 RotationFromEuler(const EulerAngles& e) {
  return (Eigen::AngleAxisd(e.yaw, Vector3::UnitZ()) *
          Eigen::AngleAxisd(e.pitch, Vector3::UnitY()) *
          Eigen::AngleAxisd(e.roll, Vector3::UnitX()))
      .toRotationMatrix();
}

EulerAngles EulerFromRotation(const Matrix3& R) {
  // Fossen (2011) eq. 2.22 inverted: R = Rz(ψ) Ry(θ) Rx(φ).
  EulerAngles e;
  e.pitch = -std::asin(std::clamp(R(2, 0), -1.0, 1.0));
  e.roll = std::atan2(R(2, 1), R(2, 2));
  e.yaw = std::atan2(R(1, 0), R(0, 0));
  return e;
}

NedFrame::NedFrame(const Vector3& gravity_W, const Vector3& east_hint_W, const Vector3& origin_W)
    : origin_W_(origin_W) {
  const double g = gravity_W.norm();
  if (!(g > 0) || !std::isfinite(g))
    throw std::invalid_argument("gravity must be non-zero and finite");
  const Vector3 down = gravity_W / g;
  const Vector3 east_horizontal = east_hint_W - east_hint_W.dot(down) * down;
  if (!(east_horizontal.norm() > 1e-9 * std::max(1.0, east_hint_W.norm()))) {
    throw std::invalid_argument("east hint must not be vertical");
  }
  const Vector3 east = east_horizontal.normalized();
  const Vector3 north = east.cross(down);  // N × E = D  ⇔  N = E × D
  R_WN_.col(0) = north;
  R_WN_.col(1) = east;
  R_WN_.col(2) = down;
}

}  // namespace avalon
