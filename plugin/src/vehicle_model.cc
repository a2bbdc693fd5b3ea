#include "avalon/vehicle_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "avalon/added_mass.h"
#include "avalon/vehicle_state.h"
#include "internal/bullet_range.h"

namespace avalon {
namespace {

[[noreturn]] void Invalid(const std::string& field, const std::string& message) {
  throw std::invalid_argument("vehicle model: " + field + ": " + message);
}

}  // namespace

Matrix6 VehicleModel::RigidBodyMassMatrix() const {
  // Fossen (2011) eq. 3.44: M_RB about O with the CG at r_g.
  const Vector3& r_g = mass.center_of_gravity;
  const double m = mass.mass;
  const Matrix3 I_o = mass.inertia - m * Skew(r_g) * Skew(r_g);  // parallel-axis theorem
  Matrix6 M = Matrix6::Zero();
  M.block<3, 3>(0, 0) = m * Matrix3::Identity();
  M.block<3, 3>(0, 3) = -m * Skew(r_g);
  M.block<3, 3>(3, 0) = m * Skew(r_g);
  M.block<3, 3>(3, 3) = I_o;
  return M;
}

Matrix6 VehicleModel::AddedMassAtOrigin() const {
  return TransportAddedMass(added_mass.matrix, added_mass.reference_point);
}

const char* StateFaultName(StateFault fault) {
  switch (fault) {
    case StateFault::kNone:
      return "none";
    case StateFault::kNonFinite:
      return "non-finite state";
    case StateFault::kSpeed:
      return "speed beyond the model's max_speed";
    case StateFault::kAngularRate:
      return "angular rate beyond the model's max_angular_rate";
  }
  return "?";
}

void ValidateVehicleModel(const VehicleModel& model) {
  if (!(model.mass.mass > 0) || !std::isfinite(model.mass.mass))
    Invalid("mass.mass", "must be positive");
  // Bullet holds the mass and its inverse, the inertia and its inverse: both must be numbers of
  // the build in use (a float turns 1e300 kg into infinity, and the body into a static one).
  const internal::MagnitudeRange invertible = internal::BulletInvertibleRange();
  if (!invertible.Contains(model.mass.mass)) {
    Invalid("mass.mass",
            internal::OutsideBulletRange(model.mass.mass, invertible, "a mass", " kg"));
  }
  if (!model.mass.center_of_gravity.allFinite())
    Invalid("mass.center_of_gravity", "must be finite");
  const Matrix3& I = model.mass.inertia;
  if (!I.allFinite()) Invalid("mass.inertia", "must be finite");
  if ((I - I.transpose()).norm() > 1e-9 * std::max(1.0, I.norm()))
    Invalid("mass.inertia", "must be symmetric");
  {
    Eigen::SelfAdjointEigenSolver<Matrix3> eig(I);
    if (!(eig.eigenvalues().minCoeff() > 0)) Invalid("mass.inertia", "must be positive definite");
    for (int i = 0; i < 3; ++i) {
      if (!invertible.Contains(eig.eigenvalues()[i])) {
        Invalid("mass.inertia", "a principal moment of " +
                                    internal::OutsideBulletRange(eig.eigenvalues()[i], invertible,
                                                                 "a moment of inertia", " kg·m²"));
      }
    }
    // Triangle inequality of principal moments: a physical body has I1 + I2 >= I3.
    const Vector3 e = eig.eigenvalues();
    if (e[0] + e[1] < e[2] * (1 - 1e-6)) {
      Invalid("mass.inertia", "principal moments violate I1 + I2 >= I3 (no real body has them)");
    }
  }
  if (!(model.hydrostatics.displaced_volume > 0) ||
      !std::isfinite(model.hydrostatics.displaced_volume)) {
    Invalid("hydrostatics.displaced_volume", "must be positive");
  }
  // The displaced water's mass ρ∇ carries the buoyancy as the mass carries the weight.
  const double displaced_mass = model.reference_density * model.hydrostatics.displaced_volume;
  if (!invertible.Contains(displaced_mass)) {
    Invalid("hydrostatics.displaced_volume",
            "the displaced water's mass " +
                internal::OutsideBulletRange(displaced_mass, invertible, "a mass", " kg"));
  }
  if (!model.hydrostatics.center_of_buoyancy.allFinite())
    Invalid("hydrostatics.center_of_buoyancy", "must be finite");
  const Matrix6& A = model.added_mass.matrix;
  if (!A.allFinite()) Invalid("added_mass", "must be finite");
  if ((A - A.transpose()).norm() > 1e-6 * std::max(1.0, A.norm())) {
    Invalid("added_mass", "the added-mass matrix must be symmetric (potential flow makes it so)");
  }
  {
    Eigen::SelfAdjointEigenSolver<Matrix6> eig(0.5 * (A + A.transpose()));
    if (eig.eigenvalues().minCoeff() < -1e-9 * std::max(1.0, A.norm())) {
      Invalid("added_mass", "the added-mass matrix must be positive semi-definite");
    }
  }
  const Matrix6 M = model.RigidBodyMassMatrix() + model.AddedMassAtOrigin();
  {
    Eigen::SelfAdjointEigenSolver<Matrix6> eig(0.5 * (M + M.transpose()));
    if (!(eig.eigenvalues().minCoeff() > 0))
      Invalid("added_mass", "M_RB + M_A must be positive definite");
  }
  if (!model.R_BS.allFinite() || std::abs(model.R_BS.determinant() - 1) > 1e-9 ||
      !(model.R_BS * model.R_BS.transpose()).isApprox(Matrix3::Identity(), 1e-9)) {
    Invalid("vehicle.body_axes", "R_BS must be a rotation");
  }
  for (const HydroTerm& term : model.terms) {
    if (!std::isfinite(term.coefficient)) Invalid("coefficients." + term.name, "must be finite");
  }
  const auto& stations = model.cross_flow.stations;
  for (size_t i = 0; i < stations.size(); ++i) {
    const CrossFlowStation& s = stations[i];
    if (!std::isfinite(s.x) || !(s.breadth >= 0) || !(s.height >= 0) || !std::isfinite(s.breadth) ||
        !std::isfinite(s.height)) {
      Invalid("cross_flow.stations[" + std::to_string(i) + "]",
              "needs finite x and breadth, height >= 0");
    }
    if (i > 0 && !(s.x > stations[i - 1].x))
      Invalid("cross_flow.stations", "x must increase strictly");
  }
  if (!stations.empty() && stations.size() < 2)
    Invalid("cross_flow.stations", "needs at least two stations");
  if (!(model.limits.max_speed > 0) || !(model.limits.max_angular_rate > 0)) {
    Invalid("vehicle.max_speed", "max_speed and max_angular_rate must be positive");
  }
  if (!(model.cross_flow.drag_coefficient_y >= 0) || !(model.cross_flow.drag_coefficient_z >= 0)) {
    Invalid("cross_flow", "drag coefficients must be non-negative");
  }
}

}  // namespace avalon
