// Trim: a fixed mass of liquid (the DSRV's mercury) moved between two tanks to pitch (or, with the
// tanks port and starboard, list) the vehicle. The two tanks are point masses at their centroids;
// the fluid moves at a limited rate toward a commanded split.
#pragma once

#include <string>
#include <string_view>

#include "avalon/effector.h"
#include "avalon/types.h"

namespace avalon {

struct TrimSystemSettings {
  std::string name = "trim";
  Vector3 forward_position = Vector3(1, 0, 0);  ///< first tank's centroid from O [m], S
  Vector3 aft_position = Vector3(-1, 0, 0);     ///< second tank's centroid from O [m], S
  double mass = 100;                            ///< total trim liquid [kg], > 0
  double max_transfer_rate = 10;                ///< [kg/s], > 0
  double initial_forward_fraction = 0.5;        ///< share in the first tank at start, [0, 1]
};

void ValidateTrimSystemSettings(const TrimSystemSettings& settings);

class TrimSystem final : public Effector {
 public:
  explicit TrimSystem(const TrimSystemSettings& settings);

  /// Share of the liquid wanted in the first (forward) tank, clamped to [0, 1]; the transfer runs
  /// at max_transfer_rate until it is reached. Throws std::invalid_argument for NaN/inf.
  void SetForwardFraction(double fraction);
  /// Puts the split at once (initial conditions).
  void ResetForwardFraction(double fraction);
  double forward_fraction() const { return fraction_; }
  double target_forward_fraction() const { return target_; }
  /// First moment of the trim liquid about O, m·r_c [kg·m], S.
  Vector3 MassMoment() const;
  const TrimSystemSettings& settings() const { return settings_; }

  std::string_view name() const override { return settings_.name; }
  void Step(const EffectorContext& ctx, EffectorOutput* out) override;

 private:
  TrimSystemSettings settings_;
  double fraction_;
  double target_;
};

}  // namespace avalon
