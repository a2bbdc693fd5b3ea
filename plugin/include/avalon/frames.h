// Frames and the one place where SNAME quantities meet the Bullet world.
//
// Frames (docs/conventions.md has the figure and the derivations):
//   W  the Bullet world. Any orientation: "down" is the direction of the world's gravity.
//   N  North-East-Down, fixed to the world at a declared origin on the mean free surface.
//   S  the SNAME body frame of a vehicle: x forward, y starboard, z down, origin at the vehicle's
//      reference point O (the point its coefficients are written about, e.g. the CB for REMUS).
//   B  the Bullet body frame of the btRigidBody: origin at the body's centre of mass, axes fixed
//      to the body. A vehicle file declares how B's axes point relative to S ("FLU": B's x is
//      forward, y is to port, z is up), and B's origin is the vehicle's nominal centre of gravity.
// Monogram notation (Drake): R_AB rotates vectors expressed in B into A; p_AoBo_A is the position
// of B's origin from A's origin, expressed in A; X_AB is the pose of B in A.
#pragma once

#include <string_view>

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btTransform.h>
#include <LinearMath/btVector3.h>
#include <Eigen/Geometry>

#include "avalon/types.h"

namespace avalon {

/// Conversions between Bullet and Eigen; Avalon computes in double whatever btScalar is.
inline Vector3 ToEigen(const btVector3& v) { return {double(v.x()), double(v.y()), double(v.z())}; }
inline btVector3 ToBullet(const Vector3& v) {
  return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z()));
}
inline Matrix3 ToEigen(const btMatrix3x3& m) {
  Matrix3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = double(m[i][j]);
  return r;
}
inline btMatrix3x3 ToBullet(const Matrix3& m) {
  return btMatrix3x3(btScalar(m(0, 0)), btScalar(m(0, 1)), btScalar(m(0, 2)), btScalar(m(1, 0)),
                     btScalar(m(1, 1)), btScalar(m(1, 2)), btScalar(m(2, 0)), btScalar(m(2, 1)),
                     btScalar(m(2, 2)));
}

/// Rotation R_BS from the SNAME frame S to a body frame B described by three letters, one per B
/// axis, naming the direction that axis points: F/A (forward/aft), R/L (starboard/port),
/// D/U (down/up). "FRD" is the identity, "FLU" is diag(1, -1, -1), "RFU" has B's x to starboard.
/// Throws std::invalid_argument unless the letters name a right-handed set of three axes.
Matrix3 RotationFromBodyAxes(std::string_view axes);

/// Roll φ, pitch θ, yaw ψ [rad]: the z-y-x Euler angles of S relative to N (Fossen 2011 §2.2.1).
struct EulerAngles {
  double roll = 0;   ///< φ, about x, in (-π, π]
  double pitch = 0;  ///< θ, about y, in [-π/2, π/2]
  double yaw = 0;    ///< ψ, about z, in (-π, π]; 0 is north, π/2 east
};

/// R_NS from Euler angles: R = Rz(ψ) Ry(θ) Rx(φ).
Matrix3 RotationFromEuler(const EulerAngles& euler);
/// Euler angles of R_NS. At θ = ±π/2 (gimbal lock) the split between φ and ψ is arbitrary.
EulerAngles EulerFromRotation(const Matrix3& R_NS);

/// The North-East-Down frame of a world, from its gravity and a hint for east.
class NedFrame {
 public:
  /// @param gravity_W world gravity [m/s^2]; its direction is "down". Must be non-zero.
  /// @param east_hint_W a direction that is not vertical; its horizontal part becomes east.
  /// @param origin_W the NED origin in the world (a point on the mean free surface) [m].
  /// Throws std::invalid_argument for zero gravity or a vertical east hint.
  NedFrame(const Vector3& gravity_W, const Vector3& east_hint_W, const Vector3& origin_W);

  const Matrix3& R_WN() const { return R_WN_; }  ///< columns: north, east, down in W
  const Vector3& origin_W() const { return origin_W_; }
  Vector3 down_W() const { return R_WN_.col(2); }

  Vector3 PositionNed(const Vector3& p_W) const { return R_WN_.transpose() * (p_W - origin_W_); }
  Vector3 PositionWorld(const Vector3& p_N) const { return origin_W_ + R_WN_ * p_N; }
  /// Depth below the mean free surface [m], positive down (the NED z coordinate).
  double Depth(const Vector3& p_W) const { return R_WN_.col(2).dot(p_W - origin_W_); }

 private:
  Matrix3 R_WN_;
  Vector3 origin_W_;
};

}  // namespace avalon
