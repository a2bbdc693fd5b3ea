// Basic value types shared by every Avalon header.
//
// Units are SI throughout (m, kg, s, N, N·m, rad). Six-vectors follow the SNAME state order
// ν = [u v w p q r]: linear components first, then angular (docs/conventions.md).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace avalon {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// Index of a degree of freedom in a six-vector, SNAME order.
enum Dof : int { kSurge = 0, kSway = 1, kHeave = 2, kRoll = 3, kPitch = 4, kYaw = 5 };

/// A force and a moment about a stated point, in a stated frame (each use names both).
struct Wrench {
  Vector3 force = Vector3::Zero();   ///< [N]
  Vector3 moment = Vector3::Zero();  ///< [N·m]

  static Wrench FromVector(const Vector6& tau) { return {tau.head<3>(), tau.tail<3>()}; }
  Vector6 ToVector() const {
    Vector6 tau;
    tau << force, moment;
    return tau;
  }
  Wrench& operator+=(const Wrench& other) {
    force += other.force;
    moment += other.moment;
    return *this;
  }
  /// Adds force f applied at point p (both in the wrench's frame, p from the wrench's point).
  void AddForceAt(const Vector3& f, const Vector3& p) {
    force += f;
    moment += p.cross(f);
  }
};

inline Wrench operator+(Wrench a, const Wrench& b) { return a += b; }

/// The skew-symmetric cross-product matrix: Skew(a) * b == a.cross(b).
inline Matrix3 Skew(const Vector3& a) {
  Matrix3 s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

}  // namespace avalon
