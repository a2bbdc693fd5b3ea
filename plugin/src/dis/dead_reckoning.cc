#include "avalon/dis/dead_reckoning.h"

#include <cmath>

#include "avalon/dis/geodesy.h"

namespace avalon {
namespace {

// Below this |ω|·t the closed forms lose digits to cancellation; the Taylor series used instead
// are exact to double precision there (next term ~ x^4 relative).
constexpr double kSeriesLimit = 1e-3;

// R1 = ∫0^t exp([ω]× τ) dτ and R2 = ∫0^t τ exp([ω]× τ) dτ (IEEE 1278.1-2012 Annex E.6),
// written as a·I + b·[ω]× + c·[ω]×², where [ω]×² = ωωᵀ − |ω|² I.
struct Integrals {
  Matrix3 R1;
  Matrix3 R2;
};

Integrals BodyIntegrals(const Vector3& w, double t) {
  const double wn = w.norm();
  const double x = wn * t;
  const Matrix3 W = Skew(w);
  const Matrix3 W2 = W * W;
  double b1, c1, b2, c2;
  if (std::fabs(x) < kSeriesLimit) {
    const double w2 = wn * wn;
    b1 = t * t / 2 - w2 * t * t * t * t / 24;
    c1 = t * t * t / 6 - w2 * t * t * t * t * t / 120;
    b2 = t * t * t / 3 - w2 * t * t * t * t * t / 30;
    c2 = t * t * t * t / 8 - w2 * t * t * t * t * t * t / 144;
  } else {
    const double s = std::sin(x);
    const double c = std::cos(x);
    b1 = (1 - c) / (wn * wn);
    c1 = (x - s) / (wn * wn * wn);
    b2 = (s - x * c) / (wn * wn * wn);
    c2 = (t * t / 2 - (c + x * s - 1) / (wn * wn)) / (wn * wn);
  }
  return {t * Matrix3::Identity() + b1 * W + c1 * W2,
          (t * t / 2) * Matrix3::Identity() + b2 * W + c2 * W2};
}

}  // namespace

bool IsRotating(DeadReckoningAlgorithm a) {
  return a == DeadReckoningAlgorithm::kRpw || a == DeadReckoningAlgorithm::kRvw ||
         a == DeadReckoningAlgorithm::kRpb || a == DeadReckoningAlgorithm::kRvb;
}

bool IsBodyAxis(DeadReckoningAlgorithm a) {
  return a == DeadReckoningAlgorithm::kFpb || a == DeadReckoningAlgorithm::kRpb ||
         a == DeadReckoningAlgorithm::kRvb || a == DeadReckoningAlgorithm::kFvb;
}

namespace {
bool IsSecondOrder(DeadReckoningAlgorithm a) {
  return a == DeadReckoningAlgorithm::kRvw || a == DeadReckoningAlgorithm::kFvw ||
         a == DeadReckoningAlgorithm::kRvb || a == DeadReckoningAlgorithm::kFvb;
}
}  // namespace

Matrix3 RotationFromAngularVelocity(const Vector3& w, double t) {
  const double wn = w.norm();
  const double x = wn * t;
  const Matrix3 W = Skew(w);
  double b, c;
  if (std::fabs(x) < kSeriesLimit) {
    b = t - wn * wn * t * t * t / 6;
    c = t * t / 2 - wn * wn * t * t * t * t / 24;
  } else {
    b = std::sin(x) / wn;
    c = (1 - std::cos(x)) / (wn * wn);
  }
  return Matrix3::Identity() + b * W + c * W * W;
}

DeadReckoningState MakeDeadReckoningState(DeadReckoningAlgorithm algorithm,
                                          const EntityMotion& motion) {
  DeadReckoningState s;
  s.algorithm = algorithm;
  s.location_E = motion.location_E;
  s.R_ES = motion.R_ES;
  s.angular_velocity_S = motion.angular_velocity_S;
  if (IsBodyAxis(algorithm)) {
    s.linear_velocity = motion.R_ES.transpose() * motion.velocity_E;
    // d/dt (R_ESᵀ v_E) = R_ESᵀ a_E − ω × (R_ESᵀ v_E).
    s.linear_acceleration = motion.R_ES.transpose() * motion.acceleration_E -
                            motion.angular_velocity_S.cross(s.linear_velocity);
  } else {
    s.linear_velocity = motion.velocity_E;
    s.linear_acceleration = motion.acceleration_E;
  }
  if (!IsSecondOrder(algorithm)) s.linear_acceleration.setZero();
  if (algorithm == DeadReckoningAlgorithm::kStatic) {
    s.linear_velocity.setZero();
    s.linear_acceleration.setZero();
    s.angular_velocity_S.setZero();
  }
  return s;
}

DeadReckonedPose DeadReckon(const DeadReckoningState& s, double dt) {
  DeadReckonedPose pose;
  pose.location_E = s.location_E;
  pose.R_ES = s.R_ES;
  const DeadReckoningAlgorithm a = s.algorithm;
  const bool moving = a >= DeadReckoningAlgorithm::kFpw && a <= DeadReckoningAlgorithm::kFvw;
  if (IsBodyAxis(a)) {
    // Annex E.6: the body-axis path, P = P0 + R0 (R1 v_S + R2 a_S); the F variants keep the
    // displayed orientation but their path still follows the body rates.
    const Integrals in = BodyIntegrals(s.angular_velocity_S, dt);
    const Vector3 a_S = IsSecondOrder(a) ? s.linear_acceleration : Vector3::Zero();
    pose.location_E += s.R_ES * (in.R1 * s.linear_velocity + in.R2 * a_S);
    const Matrix3 R_t = RotationFromAngularVelocity(s.angular_velocity_S, dt);
    pose.velocity_E = s.R_ES * R_t * (s.linear_velocity + a_S * dt);
    if (IsRotating(a)) pose.R_ES = s.R_ES * R_t;
  } else if (moving) {
    const Vector3 a_E = IsSecondOrder(a) ? s.linear_acceleration : Vector3::Zero();
    pose.location_E += s.linear_velocity * dt + 0.5 * a_E * dt * dt;
    pose.velocity_E = s.linear_velocity + a_E * dt;
    if (IsRotating(a)) pose.R_ES = s.R_ES * RotationFromAngularVelocity(s.angular_velocity_S, dt);
  }
  return pose;
}

DeadReckoningState DeadReckoningStateFromPdu(const EntityStatePdu& pdu) {
  DeadReckoningState s;
  s.algorithm = pdu.dead_reckoning_algorithm;
  s.location_E = pdu.location;
  s.R_ES = RotationFromDisEuler(pdu.orientation);
  s.linear_velocity = pdu.linear_velocity.cast<double>();
  s.linear_acceleration = pdu.linear_acceleration.cast<double>();
  s.angular_velocity_S = pdu.angular_velocity.cast<double>();
  return s;
}

void WriteDeadReckoningState(const DeadReckoningState& s, EntityStatePdu* pdu) {
  pdu->dead_reckoning_algorithm = s.algorithm;
  pdu->location = s.location_E;
  pdu->orientation = DisEulerFromRotation(s.R_ES);
  pdu->linear_velocity = s.linear_velocity.cast<float>();
  pdu->linear_acceleration = s.linear_acceleration.cast<float>();
  pdu->angular_velocity = s.angular_velocity_S.cast<float>();
}

}  // namespace avalon
