#include "avalon/geometry/mass_properties.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "avalon/added_mass.h"

namespace avalon {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A point near the mesh to integrate about, so that a mesh far from its origin loses no precision.
Vector3 ReferencePoint(const TriangleMesh& mesh) {
  return 0.5 * (mesh.BoundsMin() + mesh.BoundsMax());
}

Matrix3 InertiaFromSecondMoment(const Matrix3& C) { return C.trace() * Matrix3::Identity() - C; }

}  // namespace

RigidMass SolidProperties::Solid(double density) const {
  return {density * volume, centroid, density * InertiaFromSecondMoment(second_moment)};
}

RigidMass ShellProperties::Shell(double areal_density) const {
  return {areal_density * area, centroid, areal_density * InertiaFromSecondMoment(second_moment)};
}

RigidMass ShellProperties::ShellOfMass(double mass) const {
  if (!(area > 0)) throw std::invalid_argument("ShellOfMass: the shell has no area");
  return Shell(mass / area);
}

SolidProperties ComputeSolidProperties(const TriangleMesh& mesh) {
  // Each triangle (a, b, c) closes a signed tetrahedron with the reference point r. With
  // d = a·(b×c) (six times its signed volume), the tetrahedron contributes (Eberly 2002; the
  // covariance of a simplex): volume d/6, first moment d/24 (a+b+c), second moment
  // d/120 (aaᵀ + bbᵀ + ccᵀ + s sᵀ) with s = a+b+c, all relative to r.
  const Vector3 r = ReferencePoint(mesh);
  double volume = 0;
  Vector3 first = Vector3::Zero();
  Matrix3 second = Matrix3::Zero();
  for (const auto& tri : mesh.triangles) {
    const Vector3 a = mesh.vertices[tri[0]] - r;
    const Vector3 b = mesh.vertices[tri[1]] - r;
    const Vector3 c = mesh.vertices[tri[2]] - r;
    const double d = a.dot(b.cross(c));
    const Vector3 s = a + b + c;
    volume += d / 6.0;
    first += d / 24.0 * s;
    second +=
        d / 120.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  SolidProperties out;
  out.volume = volume;
  if (volume != 0) {
    const Vector3 centroid_r = first / volume;
    out.centroid = r + centroid_r;
    // Parallel-axis theorem for second moments: C_c = C_r - V c cᵀ.
    out.second_moment = second - volume * centroid_r * centroid_r.transpose();
  } else {
    out.centroid = r;
  }
  return out;
}

ShellProperties ComputeShellProperties(const TriangleMesh& mesh) {
  // A triangle of area A: first moment A (a+b+c)/3, second moment A/12 (aaᵀ + bbᵀ + ccᵀ + s sᵀ).
  const Vector3 r = ReferencePoint(mesh);
  double area = 0;
  Vector3 first = Vector3::Zero();
  Matrix3 second = Matrix3::Zero();
  for (const auto& tri : mesh.triangles) {
    const Vector3 a = mesh.vertices[tri[0]] - r;
    const Vector3 b = mesh.vertices[tri[1]] - r;
    const Vector3 c = mesh.vertices[tri[2]] - r;
    const double A = 0.5 * (b - a).cross(c - a).norm();
    const Vector3 s = a + b + c;
    area += A;
    first += A / 3.0 * s;
    second +=
        A / 12.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  ShellProperties out;
  out.area = area;
  if (area > 0) {
    const Vector3 centroid_r = first / area;
    out.centroid = r + centroid_r;
    out.second_moment = second - area * centroid_r * centroid_r.transpose();
  } else {
    out.centroid = r;
  }
  return out;
}

RigidMass PointMassAt(double mass, const Vector3& position) {
  return {mass, position, Matrix3::Zero()};
}

RigidMass CombineMasses(const std::vector<RigidMass>& parts) {
  RigidMass total;
  Vector3 moment = Vector3::Zero();
  for (const RigidMass& part : parts) {
    total.mass += part.mass;
    moment += part.mass * part.center;
  }
  if (!(total.mass > 0)) throw std::invalid_argument("CombineMasses: total mass must be > 0");
  total.center = moment / total.mass;
  // Parallel-axis (Steiner) theorem: J_c = J_p + m (|d|² I - d dᵀ), d from c to the part's centre.
  for (const RigidMass& part : parts) {
    const Vector3 d = part.center - total.center;
    total.inertia +=
        part.inertia + part.mass * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose());
  }
  return total;
}

EquivalentEllipsoid ComputeEquivalentEllipsoid(const SolidProperties& solid) {
  if (!(solid.volume > 0)) {
    throw std::invalid_argument("ComputeEquivalentEllipsoid: the solid has no volume");
  }
  const Eigen::SelfAdjointEigenSolver<Matrix3> eigen(solid.second_moment / solid.volume);
  const Vector3 lambda = eigen.eigenvalues();
  const Matrix3 vectors = eigen.eigenvectors();

  // Assign eigenvectors to the mesh axes by the permutation that keeps them closest to x, y, z.
  std::array<int, 3> order = {0, 1, 2}, best = order;
  double best_score = -1;
  do {
    double score = 0;
    for (int k = 0; k < 3; ++k) score += std::abs(vectors(k, order[k]));
    if (score > best_score + 1e-12) {
      best_score = score;
      best = order;
    }
  } while (std::next_permutation(order.begin(), order.end()));

  EquivalentEllipsoid out;
  out.center = solid.centroid;
  Vector3 s;
  for (int k = 0; k < 3; ++k) {
    Vector3 axis = vectors.col(best[k]);
    if (axis[k] < 0) axis = -axis;
    out.axes.col(k) = axis;
    // A solid ellipsoid has ∫x²dV / V = a²/5 along each semi-axis.
    s[k] = std::sqrt(5.0 * std::max(lambda[best[k]], 0.0));
  }
  if (out.axes.determinant() < 0) out.axes.col(2) = -out.axes.col(2);
  // Same shape, scaled to the solid's volume (4/3 π abc = V).
  const double shape_volume = 4.0 / 3.0 * kPi * s.prod();
  if (!(shape_volume > 0)) {
    throw std::invalid_argument("ComputeEquivalentEllipsoid: the solid is flat");
  }
  out.semi_axes = std::cbrt(solid.volume / shape_volume) * s;
  return out;
}

Matrix6 RotateSixByAxes(const Matrix6& M_A, const Matrix3& R_BA) {
  Matrix6 T = Matrix6::Zero();
  T.topLeftCorner<3, 3>() = R_BA;
  T.bottomRightCorner<3, 3>() = R_BA;
  return T * M_A * T.transpose();
}

Matrix6 EllipsoidAddedMassOf(const EquivalentEllipsoid& ellipsoid, double density) {
  const Matrix6 added_mass_E = EllipsoidAddedMass(ellipsoid.semi_axes.x(), ellipsoid.semi_axes.y(),
                                                  ellipsoid.semi_axes.z(), density);
  return RotateSixByAxes(added_mass_E, ellipsoid.axes);
}

std::vector<CrossFlowStation> ComputeCrossFlowStations(const TriangleMesh& mesh, int count) {
  if (count < 2) throw std::invalid_argument("ComputeCrossFlowStations: count must be >= 2");
  if (mesh.triangles.empty()) throw std::invalid_argument("ComputeCrossFlowStations: empty mesh");
  const double x_min = mesh.BoundsMin().x(), x_max = mesh.BoundsMax().x();
  if (!(x_max > x_min)) throw std::invalid_argument("ComputeCrossFlowStations: no length along x");
  std::vector<CrossFlowStation> stations(count);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count; ++i) {
    const double x = i + 1 == count ? x_max : x_min + (x_max - x_min) * i / (count - 1);
    double y_low = kInf, y_high = -kInf, z_low = kInf, z_high = -kInf;
    auto include = [&](const Vector3& p) {
      y_low = std::min(y_low, p.y());
      y_high = std::max(y_high, p.y());
      z_low = std::min(z_low, p.z());
      z_high = std::max(z_high, p.z());
    };
    // The section is where the plane x = const cuts the surface: every edge crossing it, and
    // every vertex on it (end caps lying in the plane).
    for (const auto& tri : mesh.triangles) {
      for (int k = 0; k < 3; ++k) {
        const Vector3& p = mesh.vertices[tri[k]];
        const Vector3& q = mesh.vertices[tri[(k + 1) % 3]];
        if (p.x() == x) include(p);
        if ((p.x() - x) * (q.x() - x) < 0) include(p + (q - p) * ((x - p.x()) / (q.x() - p.x())));
      }
    }
    stations[i].x = x;
    stations[i].breadth = y_high >= y_low ? y_high - y_low : 0.0;
    stations[i].height = z_high >= z_low ? z_high - z_low : 0.0;
  }
  return stations;
}

}  // namespace avalon
