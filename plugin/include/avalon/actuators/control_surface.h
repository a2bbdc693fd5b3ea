// Control surfaces as lifting surfaces: lift and drag from the local flow at the centre of
// pressure (body rotation and current included).
//
// Geometry in S: the hinge axis h (rudder: +z, stern plane: +y) and the chord axis c0 (leading
// edge direction at zero deflection, +x). A deflection δ turns the surface right-handed about h;
// its normal is n = h × c. With the flow V (water velocity relative to the surface, spanwise part
// removed) the angle of attack is α = atan2(V·n, −V·c) and
//   L = ½ρ|V|² A C_L(α) (V̂ × h),   D = ½ρ|V|² A C_D(α) V̂.
// With h = +z a positive δ gives +Y at the surface (Prestero's rudder: Yuuδr > 0); with h = +y a
// positive δ gives −Z (his stern plane: Zuuδs < 0).
//
// C_L(α) blends the linear C_Lα·α into the flat-plate C_N sin α cos α with a smooth (logistic)
// stall centred at the stall angle; C_D = C_D0 + k C_L,lin² before stall, C_N sin²α after it.
#pragma once

#include <string>
#include <string_view>

#include "avalon/actuators/servo.h"
#include "avalon/effector.h"
#include "avalon/types.h"

namespace avalon {

struct LiftCurve {
  double lift_slope = 3.12;           ///< C_Lα [1/rad] (Prestero 2001 Table A.5 for REMUS fins)
  double stall_angle = 0.26;          ///< α at the middle of the stall [rad], > 0
  double stall_width = 0.035;         ///< width of the logistic blend [rad], > 0
  double zero_lift_drag = 0.01;       ///< C_D0, parasitic drag, >= 0
  double induced_drag_factor = 0.15;  ///< k in C_D = C_D0 + k C_L² (1/(π e AR)), >= 0
  double post_stall_normal = 1.2;     ///< C_N of the stalled plate (flat plate ≈ 1.2–2), > 0

  /// Lift and drag coefficients at an angle of attack α [rad], any α in (−π, π].
  double Lift(double alpha) const;
  double Drag(double alpha) const;
};

struct ControlSurfaceSettings {
  std::string name = "fin";
  Vector3 position = Vector3::Zero();     ///< centre of pressure from O [m], S
  Vector3 hinge_axis = Vector3::UnitZ();  ///< h, S (normalised)
  Vector3 chord_axis = Vector3::UnitX();  ///< c0 at δ = 0, S; made orthogonal to h
  double area = 0.01;                     ///< planform area A [m²], > 0
  LiftCurve curve;
  ServoSettings servo;  ///< deflection limit, rate, lag
};

void ValidateControlSurfaceSettings(const ControlSurfaceSettings& settings);

class ControlSurface final : public Effector {
 public:
  explicit ControlSurface(const ControlSurfaceSettings& settings);

  /// Deflection command δ [rad]; throws std::invalid_argument for NaN/inf.
  void SetAngle(double angle) { servo_.SetCommand(angle); }
  double angle() const { return servo_.angle(); }    ///< present δ [rad]
  double angle_of_attack() const { return alpha_; }  ///< last substep's α [rad]
  const Vector3& force() const { return force_; }    ///< last substep's lift + drag [N], S
  const ControlSurfaceSettings& settings() const { return settings_; }

  /// Lift + drag [N], S, for a deflection and the flow at the surface (water relative to it),
  /// without stepping the servo. Does not allocate.
  Vector3 ForceFor(double deflection, const Vector3& flow_S, double density,
                   double* alpha = nullptr) const;

  std::string_view name() const override { return settings_.name; }
  void Step(const EffectorContext& ctx, EffectorOutput* out) override;

 private:
  ControlSurfaceSettings settings_;
  Vector3 hinge_;
  Vector3 chord0_;
  Servo servo_;
  double alpha_ = 0;
  Vector3 force_ = Vector3::Zero();
};

}  // namespace avalon
