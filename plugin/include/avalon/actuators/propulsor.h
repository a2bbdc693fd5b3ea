// The DSRV's main propulsion: a shrouded propeller at the stern that swivels in azimuth and
// elevation (Zehner 1993 §III.B.2.c: "a shrouded propeller with two degrees of freedom").
//
// The thrust axis is d = (cos ε cos α, cos ε sin α, −sin ε) in S for azimuth α and elevation ε.
// Signs follow the SNAME fin convention so the propulsor and the thesis's rudder/stern-plane
// approximation steer alike: positive azimuth swings the thrust toward starboard (+y), which at a
// stern propulsor yaws the bow to port (like a positive rudder, Prestero 2001 Fig 4-1); positive
// elevation tilts it up (−z), which pitches the bow down (like a positive stern plane).
//
// The shroud as a ring wing (DuctSettings): a duct of diameter D and chord c around the propeller,
// its axis the thrust axis d (it swivels with it), gives a normal force at its centre of pressure
// p_d = p_prop + x_cp d from the water's velocity relative to it there, V = FlowAt(p_d) (body
// rotation and current included), split along and across the axis, V_a = (V·d) d, V_⊥ = V − V_a:
//   N = ½ ρ D c C_Lα |V·d| V_⊥      (along V_⊥: the cross-flow pushes the duct with it)
// which at a small local angle α = |V_⊥| / |V·d| is q D c C_Lα α, the ring wing's lift on its
// projected area D·c. C_Lα is RingWingLiftSlope(D/c) unless the file gives it. The axial part
// of the duct's own force (its thrust share and drag) is the propeller curves' and the hull's.
#pragma once

#include <string>
#include <string_view>

#include "avalon/actuators/servo.h"
#include "avalon/actuators/thruster.h"
#include "avalon/effector.h"

namespace avalon {

/// Lift slope of a ring wing dC_L/dα [1/rad] on its projected area D·c, for Λ = D/c > 0: the
/// blend 2π²Λ / (π + √(π² + 4Λ²)) of its two limits (docs/references.md §8): slender-body
/// theory, where a ring wing lifts twice a planar wing of its span, C_Lα = πΛ (Λ → 0); and
/// lifting-line theory for sections of slope 2π around the ring with Prandtl's ring-wing induced
/// angle (half the planar wing's), C_Lα = π² / (1 + π / (2Λ)) (Λ → ∞). Helmbold's equation for
/// planar wings blends its limits the same way.
double RingWingLiftSlope(double aspect_ratio);

/// The shroud as a ring wing. A diameter of 0 (the default) gives no duct lift.
struct DuctSettings {
  double diameter = 0;  ///< D [m], >= 0
  double chord = 0;     ///< c [m], > 0 when D > 0
  /// dC_L/dα on D·c [1/rad]; 0 = RingWingLiftSlope(D / c).
  double lift_slope = 0;
  /// Centre of pressure from the propeller centre along the duct axis d [m], + forward.
  double center_of_pressure = 0;
};

struct VectoredPropulsorSettings {
  /// Propeller, rotor and limits; its `direction` is the thrust axis at zero angles (usually +x)
  /// and its `name` is the propulsor's name.
  ThrusterSettings thruster;
  ServoSettings azimuth;    ///< α: limit and slew rate [rad, rad/s]
  ServoSettings elevation;  ///< ε: limit and slew rate [rad, rad/s]
  DuctSettings duct;        ///< the shroud's ring-wing lift (none by default)
};

class VectoredPropulsor final : public Effector {
 public:
  /// Throws std::invalid_argument for invalid settings or a zero-angle direction that is not +x
  /// within 1e-9 (the angles are defined about the body axes).
  explicit VectoredPropulsor(const VectoredPropulsorSettings& settings);

  // Commands. Throw std::invalid_argument for NaN/inf.
  void SetRpm(double rpm) { thruster_.SetRpm(rpm); }                        ///< [rev/min]
  void SetNormalized(double command) { thruster_.SetNormalized(command); }  ///< [−1, 1]
  void SetAzimuth(double angle) { azimuth_.SetCommand(angle); }             ///< α command [rad]
  void SetElevation(double angle) { elevation_.SetCommand(angle); }         ///< ε command [rad]

  double azimuth() const { return azimuth_.angle(); }                     ///< present α [rad]
  double elevation() const { return elevation_.angle(); }                 ///< present ε [rad]
  double azimuth_limit() const { return azimuth_.settings().limit; }      ///< [rad]
  double elevation_limit() const { return elevation_.settings().limit; }  ///< [rad]
  const Thruster& thruster() const { return thruster_; }
  Thruster& thruster() { return thruster_; }
  /// The duct's lift slope in use [1/rad] on D·c (0 without a duct).
  double duct_lift_slope() const { return duct_slope_; }
  /// Last substep's duct normal force N [N], S (zero without a duct).
  const Vector3& duct_force() const { return duct_force_; }
  const DuctSettings& duct() const { return duct_; }

  std::string_view name() const override { return thruster_.name(); }
  void Step(const EffectorContext& ctx, EffectorOutput* out) override;

 private:
  Thruster thruster_;
  Servo azimuth_;
  Servo elevation_;
  DuctSettings duct_;
  double duct_slope_ = 0;
  Vector3 duct_force_ = Vector3::Zero();
};

}  // namespace avalon
