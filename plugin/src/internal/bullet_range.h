// The numbers the Bullet build in use can hold, for the checks that reject a file value Bullet
// would turn into infinity or zero, and the words their messages use to name that build.
#pragma once

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>

#include <LinearMath/btScalar.h>

namespace avalon::internal {

/// "single-precision Bullet (btScalar = float)" or "double-precision Bullet (btScalar = double)".
inline const char* BulletBuildName() {
  return sizeof(btScalar) == sizeof(float) ? "single-precision Bullet (btScalar = float)"
                                           : "double-precision Bullet (btScalar = double)";
}

/// A closed range of magnitudes.
struct MagnitudeRange {
  double min = 0;
  double max = 0;
  bool Contains(double x) const { return x >= min && x <= max; }
};

/// The largest finite btScalar, and 0: what any number handed to Bullet must stay within.
inline MagnitudeRange BulletScalarRange() {
  return {0, double(std::numeric_limits<btScalar>::max())};
}

/// The positive values Bullet holds together with their inverse (a mass and 1/m, a principal
/// moment of inertia and 1/I): both are normal btScalar numbers. Single precision: 2.9e-39 to
/// 8.5e37; double: 5.6e-309 to 4.5e307.
inline MagnitudeRange BulletInvertibleRange() {
  const double lo = double(std::numeric_limits<btScalar>::min());  // smallest normal
  const double hi = double(std::numeric_limits<btScalar>::max());
  return {std::max(lo, 1.0 / hi), std::min(hi, 1.0 / lo)};
}

/// "<value><unit> is outside the range of <build> for <what>: <min> to <max><unit>".
inline std::string OutsideBulletRange(double value, const MagnitudeRange& range, const char* what,
                                      const char* unit = "") {
  char text[256];
  std::snprintf(text, sizeof(text), "%.6g%s is outside the range of %s for %s: %.6g to %.6g%s",
                value, unit, BulletBuildName(), what, range.min, range.max, unit);
  return text;
}

}  // namespace avalon::internal
