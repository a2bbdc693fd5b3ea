// DIS dead reckoning (IEEE 1278.1-2012 Annex E): what every node extrapolates between updates.
//
// Frames as in geodesy.h: E is ECEF, S the body frame. The body rotates with the constant body
// angular velocity ω_S: R_ES(t) = R_ES(0) · exp([ω_S]× t). World algorithms (W) hold velocity
// (P) or acceleration (V) constant in E; body algorithms (B) hold them constant in the rotating
// body, so the path is P(t) = P0 + R_ES(0) · (R1(t) v_S + R2(t) a_S) with the standard's R1, R2.
#pragma once

#include "avalon/dis/entity_state_pdu.h"
#include "avalon/types.h"

namespace avalon {

/// The dead-reckoning inputs of one update, in double. Velocity and acceleration are in E for
/// algorithms 1–5 and in S for 6–9 (exactly as the PDU carries them).
struct DeadReckoningState {
  DeadReckoningAlgorithm algorithm = DeadReckoningAlgorithm::kRvw;
  Vector3 location_E = Vector3::Zero();           ///< [m]
  Matrix3 R_ES = Matrix3::Identity();             ///< body axes in ECEF
  Vector3 linear_velocity = Vector3::Zero();      ///< [m/s], E or S (see algorithm)
  Vector3 linear_acceleration = Vector3::Zero();  ///< [m/s^2], E or S (see algorithm)
  Vector3 angular_velocity_S = Vector3::Zero();   ///< [rad/s], body axes
};

/// True motion of an entity at one instant, in the frames a sender knows it.
struct EntityMotion {
  Vector3 location_E = Vector3::Zero();          ///< [m]
  Matrix3 R_ES = Matrix3::Identity();            ///< body axes in ECEF
  Vector3 velocity_E = Vector3::Zero();          ///< of the body origin [m/s], ECEF axes
  Vector3 acceleration_E = Vector3::Zero();      ///< d(velocity_E)/dt [m/s^2], ECEF axes
  Vector3 angular_velocity_S = Vector3::Zero();  ///< [rad/s], body axes
};

/// An extrapolated pose.
struct DeadReckonedPose {
  Vector3 location_E = Vector3::Zero();  ///< [m]
  Matrix3 R_ES = Matrix3::Identity();
  Vector3 velocity_E = Vector3::Zero();  ///< [m/s]
};

/// True for the algorithms that rotate the orientation (RPW, RVW, RPB, RVB).
bool IsRotating(DeadReckoningAlgorithm algorithm);
/// True for the body-axis algorithms (FPB, RPB, RVB, FVB).
bool IsBodyAxis(DeadReckoningAlgorithm algorithm);

/// The state to send for algorithm, from true motion: body-axis algorithms get
/// v_S = R_SEᵀ v_E and a_S = R_ESᵀ a_E − ω_S × v_S (the rate of change of the body components);
/// first-order algorithms get zero acceleration; non-rotating ones keep ω (receivers ignore it).
DeadReckoningState MakeDeadReckoningState(DeadReckoningAlgorithm algorithm,
                                          const EntityMotion& motion);

/// The pose dt [s] after the update (dt may be negative for small clock differences). Static,
/// Other and unknown algorithms keep the pose. Never allocates or throws.
DeadReckonedPose DeadReckon(const DeadReckoningState& state, double dt);

/// The rotation exp([w]× t) (Rodrigues), with a series near |w| t = 0.
Matrix3 RotationFromAngularVelocity(const Vector3& w, double t);

/// PDU fields ↔ state (floats widened to double; orientation through DIS Euler angles).
DeadReckoningState DeadReckoningStateFromPdu(const EntityStatePdu& pdu);
void WriteDeadReckoningState(const DeadReckoningState& state, EntityStatePdu* pdu);

}  // namespace avalon
