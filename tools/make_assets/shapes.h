// Building blocks for the asset meshes: solids of revolution (with holes for tunnels), rings,
// lofted sections, and the height of a polygonal hull for parts that sit on it.
#ifndef AVALON_TOOLS_MAKE_ASSETS_SHAPES_H_
#define AVALON_TOOLS_MAKE_ASSETS_SHAPES_H_

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "asset_mesh.h"

namespace avalon {

/// A point of a meridian profile: position along the axis s [m] and radius r [m] (>= 0).
struct ProfilePoint {
  double s = 0.0;
  double r = 0.0;
};

/// Where a revolved surface sits: point = origin + s * axis + r * (cos(theta) e1 + sin(theta) e2),
/// with e1 x e2 = axis; theta_j = 2 pi j / segments.
struct RevolutionFrame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitY();
  Eigen::Vector3d e2 = Eigen::Vector3d::UnitZ();
};

/// Axis along +x through origin; theta = 0 is port (+y), 90 degrees is up (+z).
RevolutionFrame FrameAlongX(const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());
/// Axis along +z through origin; theta = 0 is +x, 90 degrees is +y.
RevolutionFrame FrameAlongZ(const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());

/// The vertex grid of a revolved surface: rings[i][j] is the vertex of profile point i at angle j
/// (empty for profile points on the axis, which are the single vertex poles[i]).
struct RevolvedGrid {
  std::vector<std::vector<int>> rings;
  std::vector<int> poles;
  int segments = 0;
};

/// Adds a solid of revolution whose profile starts and ends on the axis (r = 0 there, r > 0 in
/// between). skip(i, j) leaves out the quad between profile points i, i + 1 and angles j, j + 1
/// (for tunnel holes, closed afterwards by the caller). The winding is made outward only by
/// OrientOutward once the component is closed.
RevolvedGrid AddSolidOfRevolution(AssetMesh& mesh, const std::vector<ProfilePoint>& profile,
                                  int segments, const RevolutionFrame& frame,
                                  const std::function<bool(int, int)>& skip = {});

/// Adds a ring (torus topology): the closed profile polygon (all r > 0, listed without repeating
/// the first point) swept around the axis. Oriented outward.
RevolvedGrid AddRing(AssetMesh& mesh, const std::vector<ProfilePoint>& closed_profile, int segments,
                     const RevolutionFrame& frame);

/// Adds a solid lofted through closed sections (each a polygon with the same vertex count, star-
/// shaped about its centroid), capped at both ends by fans from the section centroid. Oriented
/// outward.
void AddLoft(AssetMesh& mesh, const std::vector<std::vector<Eigen::Vector3d>>& sections);

/// Height z [m] of the lower (upper = false) or upper boundary of the regular polygon with
/// `segments` vertices at radius `radius` and angles 2 pi j / segments measured from +y toward +z
/// (the cross-section of a hull built with FrameAlongX), at lateral position y (|y| < radius).
double PolygonBoundaryHeight(double radius, int segments, double y, bool upper);

/// Station positions: the given key positions (kept exactly) plus evenly spaced fill between
/// consecutive keys, no gap wider than max_spacing. Sorted ascending.
std::vector<double> FillStations(std::vector<double> keys, double max_spacing);

}  // namespace avalon

#endif  // AVALON_TOOLS_MAKE_ASSETS_SHAPES_H_
