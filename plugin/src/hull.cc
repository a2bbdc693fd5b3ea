#include "avalon/hull.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "avalon/water.h"

namespace avalon {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

SphereHull::SphereHull(double radius, const Vector3& center_B)
    : radius_(radius), center_B_(center_B) {
  if (!(radius > 0) || !std::isfinite(radius) || !center_B.allFinite()) {
    throw std::invalid_argument("sphere hull: radius must be positive and the centre finite");
  }
}

double SphereHull::volume() const { return 4.0 / 3.0 * kPi * radius_ * radius_ * radius_; }

SubmergedVolume SphereHull::Submerged(const Matrix3& R_WB, const Vector3& p_WoBo_W,
                                      const Water& water) const {
  const Vector3 center_W = p_WoBo_W + R_WB * center_B_;
  const double R = radius_;
  // Height of the submerged spherical cap, h in [0, 2R]; the cap lies on the down side.
  const double h = std::clamp(water.Depth(center_W) + R, 0.0, 2.0 * R);
  SubmergedVolume out;
  out.volume = kPi * h * h * (3.0 * R - h) / 3.0;
  if (h <= 0) {
    out.centroid_B = center_B_;
    return out;
  }
  // Centroid of a cap of height h lies 3(2R − h)² / (4(3R − h)) from the centre, towards the cap.
  const double offset = 3.0 * (2.0 * R - h) * (2.0 * R - h) / (4.0 * (3.0 * R - h));
  const Vector3 centroid_W = center_W + offset * water.ned().down_W();
  out.centroid_B = R_WB.transpose() * (centroid_W - p_WoBo_W);
  return out;
}

}  // namespace avalon
