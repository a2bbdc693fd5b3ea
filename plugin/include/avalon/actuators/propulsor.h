// The DSRV's main propulsion: a shrouded propeller at the stern that swivels in azimuth and
// elevation (Zehner 1993 §III.B.2.c: "a shrouded propeller with two degrees of freedom").
//
// The thrust axis is d = (cos ε cos α, cos ε sin α, −sin ε) in S for azimuth α and elevation ε.
// Signs follow the SNAME fin convention so the propulsor and the thesis's rudder/stern-plane
// approximation steer alike: positive azimuth swings the thrust toward starboard (+y), which at a
// stern propulsor yaws the bow to port (like a positive rudder, Prestero 2001 Fig 4-1); positive
// elevation tilts it up (−z), which pitches the bow down (like a positive stern plane).
#pragma once

#include <string>
#include <string_view>

#include "avalon/actuators/servo.h"
#include "avalon/actuators/thruster.h"
#include "avalon/effector.h"

namespace avalon {

struct VectoredPropulsorSettings {
  /// Propeller, rotor and limits; its `direction` is the thrust axis at zero angles (usually +x)
  /// and its `name` is the propulsor's name.
  ThrusterSettings thruster;
  ServoSettings azimuth;    ///< α: limit and slew rate [rad, rad/s]
  ServoSettings elevation;  ///< ε: limit and slew rate [rad, rad/s]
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

  std::string_view name() const override { return thruster_.name(); }
  void Step(const EffectorContext& ctx, EffectorOutput* out) override;

 private:
  Thruster thruster_;
  Servo azimuth_;
  Servo elevation_;
};

}  // namespace avalon
