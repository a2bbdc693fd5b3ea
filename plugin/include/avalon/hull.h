// Hulls give the submerged volume and its centroid for the body's pose: the buoyancy.
//
// Centroids are in the Bullet body frame B (origin at the body's centre of mass).
#pragma once

#include "avalon/types.h"

namespace avalon {

class Water;

struct SubmergedVolume {
  double volume = 0;                     ///< [m^3], >= 0
  Vector3 centroid_B = Vector3::Zero();  ///< centre of buoyancy [m], B; meaningless if volume 0
};

class Hull {
 public:
  virtual ~Hull() = default;
  /// Volume when fully submerged [m^3].
  virtual double volume() const = 0;
  /// Centroid of the volume when fully submerged [m], B.
  virtual Vector3 centroid_B() const = 0;
  /// The part below the free surface for a body pose R_WB, p_WoBo_W. Called once per substep;
  /// must not throw or allocate.
  virtual SubmergedVolume Submerged(const Matrix3& R_WB, const Vector3& p_WoBo_W,
                                    const Water& water) const = 0;
};

/// A hull that is always fully submerged: constant volume at a fixed centre of buoyancy.
class SubmergedHull final : public Hull {
 public:
  SubmergedHull(double volume, const Vector3& centroid_B) : full_{volume, centroid_B} {}
  double volume() const override { return full_.volume; }
  Vector3 centroid_B() const override { return full_.centroid_B; }
  SubmergedVolume Submerged(const Matrix3&, const Vector3&, const Water&) const override {
    return full_;
  }

 private:
  SubmergedVolume full_;
};

/// A sphere of radius R centred at a body point: exact spherical-cap volume and centroid, so a
/// body surfaces and floats continuously.
class SphereHull final : public Hull {
 public:
  SphereHull(double radius, const Vector3& center_B);
  double volume() const override;
  Vector3 centroid_B() const override { return center_B_; }
  SubmergedVolume Submerged(const Matrix3& R_WB, const Vector3& p_WoBo_W,
                            const Water& water) const override;

 private:
  double radius_;
  Vector3 center_B_;
};

}  // namespace avalon
