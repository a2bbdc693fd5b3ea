// The scene's NED frame on the WGS84 Earth, and DIS orientation angles.
//
// Frames: E is ECEF (WGS84, x through lat 0 lon 0, z through the north pole); N is the scene's
// North-East-Down frame, a tangent plane at the geodetic origin; S is a vehicle's SNAME body frame
// (x forward, y starboard, z down), which is also the DIS body frame. p_E = p0_E + R_EN · p_N is
// exact (a local Cartesian frame), so both directions are closed-form and allocation-free.
#pragma once

#include "avalon/dis/entity_state_pdu.h"
#include "avalon/types.h"

namespace avalon {

/// Where the scene's NED origin is on the Earth.
struct GeodeticOrigin {
  double latitude_deg = 0;   ///< geodetic latitude [deg], in [-90, 90], north positive
  double longitude_deg = 0;  ///< longitude [deg], east positive
  double altitude = 0;       ///< height above the WGS84 ellipsoid [m]; the sea surface ≈ 0
};

/// The scene's NED frame placed on the WGS84 ellipsoid.
class LocalTangentFrame {
 public:
  /// Throws ConfigError (field "latitude_deg", "longitude_deg" or "altitude") for a latitude
  /// outside [-90, 90] or any non-finite value.
  explicit LocalTangentFrame(const GeodeticOrigin& origin);

  const GeodeticOrigin& origin() const { return origin_; }
  /// The origin in ECEF [m].
  const Vector3& origin_E() const { return origin_E_; }
  /// Columns: north, east and down at the origin, in ECEF.
  const Matrix3& R_EN() const { return R_EN_; }

  Vector3 EcefFromNed(const Vector3& p_N) const { return origin_E_ + R_EN_ * p_N; }
  Vector3 NedFromEcef(const Vector3& p_E) const { return R_EN_.transpose() * (p_E - origin_E_); }

 private:
  GeodeticOrigin origin_;
  Vector3 origin_E_;
  Matrix3 R_EN_;
};

/// DIS psi, theta, phi of a body whose axes are R_ES (columns: body x, y, z in ECEF). At the
/// singularity |theta| = π/2 (body x along ECEF z), phi is set to 0 and psi carries the rest.
DisEulerAngles DisEulerFromRotation(const Matrix3& R_ES);
/// R_ES = Rz(psi) · Ry(theta) · Rx(phi), computed in double.
Matrix3 RotationFromDisEuler(const DisEulerAngles& angles);

}  // namespace avalon
