// The hydrodynamic description of a vehicle: what a vehicle file holds, as plain structs.
//
// Everything here is in the SNAME body frame S (x forward, y starboard, z down) about the
// vehicle's reference point O, in SI units, exactly as the literature states it. Positions are
// from O. The Bullet body frame B is related to S by `R_BS` (the file's `body_axes`) and has its
// origin at the nominal centre of gravity (frames.h).
#pragma once

#include <string>
#include <vector>

#include "avalon/coefficients.h"
#include "avalon/types.h"

namespace avalon {

struct MassProperties {
  double mass = 0;                              ///< dry mass [kg], > 0 (payloads add to it)
  Vector3 center_of_gravity = Vector3::Zero();  ///< r_OG [m], S
  Matrix3 inertia = Matrix3::Zero();            ///< about the CG, S axes [kg·m^2], SPD
};

struct Hydrostatics {
  double displaced_volume = 0;                   ///< fully submerged volume ∇ [m^3], > 0
  Vector3 center_of_buoyancy = Vector3::Zero();  ///< r_OB when fully submerged [m], S
};

/// Which part of the translational added mass is folded into Bullet's own (scalar) mass.
/// It changes only what contacts see (Bullet solves contacts with its mass); free motion uses the
/// full 6×6 matrix whatever is chosen. Choose the axis along which the body meets things: heave
/// for a vehicle that lands on a seat or the seabed (docs/integration.md, "What Bullet holds, and
/// why").
enum class AddedMassAbsorption { kNone, kMinimum, kMean, kMaximum, kSurge, kSway, kHeave };

struct AddedMass {
  /// M_A [kg, kg·m, kg·m^2], symmetric positive semi-definite, about `reference_point`, S axes,
  /// ordered [u v w p q r]. Positive: M_A = -[X_u̇ X_v̇ ...; ...].
  Matrix6 matrix = Matrix6::Zero();
  Vector3 reference_point = Vector3::Zero();  ///< from O [m], S
  /// Add the added-mass Coriolis-centripetal term C_A(ν_r)ν_r (Fossen 2011 eq. 6.43; it carries the
  /// Munk moment). Turn off only when the vehicle's coefficients already contain those terms
  /// (Prestero's Xwq, Yur_a, Nuv_a, ...).
  bool coriolis = true;
  AddedMassAbsorption absorption = AddedMassAbsorption::kMean;
};

/// One station of the hull for Zehner's cross-flow drag (Appendix C `cf_heave`, `cf_sway`, ...).
struct CrossFlowStation {
  double x = 0;        ///< along the body x axis from O [m]
  double breadth = 0;  ///< hull breadth there [m] (meets vertical flow)
  double height = 0;   ///< hull height there [m] (meets lateral flow)
};

/// Cross-flow drag integrated along the hull: at each station the flow (v + x r, w - x q) gives a
/// drag per unit length ½ρ (C_dy h (v+xr)^2 + C_dz b (w-xq)^2) opposing the local flow; the
/// stations are integrated with the trapezoid rule, as in the thesis.
struct CrossFlow {
  std::vector<CrossFlowStation> stations;  ///< x strictly increasing; empty = no cross-flow drag
  double drag_coefficient_y = 1.2;         ///< C_dy for lateral flow (thesis: C_d = 1.2)
  double drag_coefficient_z = 1.2;         ///< C_dz for vertical flow
};

/// What the model claims to be valid for. A state beyond these (or not finite) is reported as a
/// fault (VehicleState::fault): a sign typo or an unstable set of coefficients, not a manoeuvre.
struct ModelLimits {
  double max_speed = 50.0;         ///< through the water, |v_r| of O [m/s], > 0 (`max_speed`)
  double max_angular_rate = 20.0;  ///< |ω| [rad/s], > 0 (`max_angular_rate`)
};

struct VehicleModel {
  std::string name;
  std::string source;                  ///< file it came from, for messages
  Matrix3 R_BS = Matrix3::Identity();  ///< S → Bullet body axes (`body_axes`)
  MassProperties mass;
  Hydrostatics hydrostatics;
  AddedMass added_mass;
  std::vector<HydroTerm> terms;  ///< dimensional coefficient terms
  CrossFlow cross_flow;
  /// Density the coefficients were made for [kg/m^3]. Informational: forces use the Water's ρ.
  double reference_density = 1025.0;
  ModelLimits limits;

  /// Position of O in the Bullet body frame [m]: O sits at -r_OG from the nominal CG.
  Vector3 p_BoO_B() const { return R_BS * (-mass.center_of_gravity); }
  /// Rigid-body mass matrix about O (Fossen 2011 eq. 3.44), for the dry mass.
  Matrix6 RigidBodyMassMatrix() const;
  /// M_A transported to O: Hᵀ M_A H with H = [I S(r)ᵀ; 0 I], r = reference point from O.
  Matrix6 AddedMassAtOrigin() const;
};

/// Checks a model as an API entry check: positive mass and volume, SPD inertia, symmetric PSD
/// added mass, SPD total mass matrix, finite numbers, increasing stations. Throws
/// std::invalid_argument naming the field.
void ValidateVehicleModel(const VehicleModel& model);

}  // namespace avalon
