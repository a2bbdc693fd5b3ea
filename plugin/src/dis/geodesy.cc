#include "avalon/dis/geodesy.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <GeographicLib/Geocentric.hpp>

#include "avalon/error.h"

namespace avalon {

LocalTangentFrame::LocalTangentFrame(const GeodeticOrigin& origin) : origin_(origin) {
  constexpr const char* kWhere = "geodetic origin";
  if (!std::isfinite(origin.latitude_deg) || std::fabs(origin.latitude_deg) > 90.0) {
    throw ConfigError(
        kWhere, 0, "latitude_deg",
        "must be finite and in [-90, 90], got " + std::to_string(origin.latitude_deg));
  }
  if (!std::isfinite(origin.longitude_deg)) {
    throw ConfigError(kWhere, 0, "longitude_deg", "must be finite");
  }
  if (!std::isfinite(origin.altitude)) throw ConfigError(kWhere, 0, "altitude", "must be finite");

  // GeographicLib returns the ECEF position and the rotation M whose columns are east, north and
  // up in ECEF (Geocentric::Forward, "M" is the local ENU → ECEF rotation).
  std::vector<double> m(9);
  double x = 0, y = 0, z = 0;
  GeographicLib::Geocentric::WGS84().Forward(origin.latitude_deg, origin.longitude_deg,
                                             origin.altitude, x, y, z, m);
  origin_E_ = {x, y, z};
  Matrix3 R_EEnu;
  R_EEnu << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  // NED from ENU: north = ENU y, east = ENU x, down = -ENU z.
  R_EN_.col(0) = R_EEnu.col(1);
  R_EN_.col(1) = R_EEnu.col(0);
  R_EN_.col(2) = -R_EEnu.col(2);
}

DisEulerAngles DisEulerFromRotation(const Matrix3& R) {
  // IEEE 1278.1 §B (Euler angles z-y-x): R = Rz(psi) Ry(theta) Rx(phi), so R20 = -sin(theta),
  // R10/R00 = tan(psi), R21/R22 = tan(phi).
  DisEulerAngles a;
  const double s = std::clamp(-R(2, 0), -1.0, 1.0);
  a.theta = float(std::asin(s));
  if (std::fabs(s) < 1.0 - 1e-12) {
    a.psi = float(std::atan2(R(1, 0), R(0, 0)));
    a.phi = float(std::atan2(R(2, 1), R(2, 2)));
  } else {
    // Gimbal lock: only psi - phi·sign(theta) is defined; take phi = 0, then
    // R01 = -sin(psi) and R11 = cos(psi).
    a.phi = 0;
    a.psi = float(std::atan2(-R(0, 1), R(1, 1)));
  }
  return a;
}

Matrix3 RotationFromDisEuler(const DisEulerAngles& a) {
  return (Eigen::AngleAxisd(double(a.psi), Vector3::UnitZ()) *
          Eigen::AngleAxisd(double(a.theta), Vector3::UnitY()) *
          Eigen::AngleAxisd(double(a.phi), Vector3::UnitX()))
      .toRotationMatrix();
}

}  // namespace avalon
