#include "avalon/geometry/mesh_hull.h"

#include <stdexcept>

#include "avalon/geometry/mass_properties.h"
#include "avalon/water.h"

namespace avalon {

MeshHull::MeshHull(const TriangleMesh& mesh_B)
    : vertices_(mesh_B.vertices), triangles_(mesh_B.triangles), depth_(mesh_B.vertices.size()) {
  if (vertices_.empty() || triangles_.empty()) {
    throw std::invalid_argument("MeshHull: the mesh is empty");
  }
  for (const auto& tri : triangles_)
    for (int v : tri)
      if (v < 0 || v >= int(vertices_.size())) {
        throw std::invalid_argument("MeshHull: triangle index out of range");
      }
  precomputed_.reserve(triangles_.size());
  for (const auto& tri : triangles_) {
    const Vector3& a = vertices_[tri[0]];
    const Vector3& b = vertices_[tri[1]];
    const Vector3& c = vertices_[tri[2]];
    precomputed_.push_back({(b - a).cross(c - a), a + b + c, a.dot(b.cross(c))});
  }
  const SolidProperties solid = ComputeSolidProperties(mesh_B);
  if (!(solid.volume > 0)) {
    throw std::invalid_argument("MeshHull: the mesh has no positive volume (validate it first)");
  }
  full_.volume = solid.volume;
  full_.centroid_B = solid.centroid;
  // Bounding sphere about the box centre (not minimal, but within √3 of it, and cheap).
  sphere_center_B_ = 0.5 * (mesh_B.BoundsMin() + mesh_B.BoundsMax());
  sphere_radius_ = 0;
  for (const Vector3& v : vertices_) {
    sphere_radius_ = std::max(sphere_radius_, (v - sphere_center_B_).norm());
  }
}

SubmergedVolume MeshHull::Submerged(const Matrix3& R_WB, const Vector3& p_WoBo_W,
                                    const Water& water) const {
  const Vector3 down_B = R_WB.transpose() * water.ned().down_W();
  return SubmergedBelowPlane(down_B, water.Depth(p_WoBo_W));
}

SubmergedVolume MeshHull::SubmergedBelowPlane(const Vector3& down_B, double depth_of_origin) const {
  // Fast paths: the bounding sphere wholly below or wholly above the surface.
  const double center_depth = down_B.dot(sphere_center_B_) + depth_of_origin;
  if (center_depth - sphere_radius_ >= 0) return full_;
  if (center_depth + sphere_radius_ <= 0) return {};

  // Depth of each vertex; the apex P of the tetrahedron fan is the sphere centre projected onto
  // the surface (depth 0), close to the hull so that the sums keep their precision.
  const int n = int(vertices_.size());
  for (int i = 0; i < n; ++i) depth_[i] = down_B.dot(vertices_[i]) + depth_of_origin;
  const Vector3 apex = sphere_center_B_ - center_depth * down_B;

  // Sum over the clipped triangles of d = a'·(b'×c') (six times the signed volume of the
  // tetrahedron P a b c, primes relative to P) and of d (a'+b'+c') (24 times its first moment).
  // A wholly submerged triangle uses its precomputed D, N, S: d = D - P·N, and its moment
  // d (S - 3P) is accumulated as Σ d S, the -3P Σ d being added once at the end.
  double six_volume = 0;
  Vector3 moment_S = Vector3::Zero();  // Σ d S over wholly submerged triangles (about B's origin)
  Vector3 moment = Vector3::Zero();    // Σ d (a'+b'+c') over clipped triangles (about P)
  double six_volume_clipped = 0;
  auto add = [&](const Vector3& a, const Vector3& b, const Vector3& c) {
    const double d = a.dot(b.cross(c));
    six_volume_clipped += d;
    moment += d * (a + b + c);
  };
  const int triangle_count = int(triangles_.size());
  for (int t = 0; t < triangle_count; ++t) {
    const auto& tri = triangles_[t];
    const double d0 = depth_[tri[0]], d1 = depth_[tri[1]], d2 = depth_[tri[2]];
    const int below = (d0 > 0) + (d1 > 0) + (d2 > 0);
    if (below == 0) continue;
    if (below == 3) {
      const TrianglePrecomputed& pre = precomputed_[t];
      const double d = pre.triple - apex.dot(pre.normal);
      six_volume += d;
      moment_S += d * pre.sum;
      continue;
    }
    const Vector3 p0 = vertices_[tri[0]] - apex;
    const Vector3 p1 = vertices_[tri[1]] - apex;
    const Vector3 p2 = vertices_[tri[2]] - apex;
    // Rotate the corners (keeping the winding) so that corner a is the odd one out: the only one
    // below (below == 1) or the only one above (below == 2).
    const bool odd_is_below = below == 1;
    const Vector3 *a = &p0, *b = &p1, *c = &p2;
    double da = d0, db = d1, dc = d2;
    if (((d1 > 0) == odd_is_below) && ((d0 > 0) != odd_is_below)) {
      a = &p1, b = &p2, c = &p0;
      da = d1, db = d2, dc = d0;
    } else if (((d2 > 0) == odd_is_below) && ((d0 > 0) != odd_is_below)) {
      a = &p2, b = &p0, c = &p1;
      da = d2, db = d0, dc = d1;
    }
    // Points where edges a-b and c-a cross the surface (depth 0 by linear interpolation).
    const Vector3 ab = *a + (*b - *a) * (da / (da - db));
    const Vector3 ca = *a + (*c - *a) * (da / (da - dc));
    if (odd_is_below) {
      add(*a, ab, ca);  // the corner triangle a, ab, ca
    } else {
      add(ab, *b, *c);  // the quadrilateral ab, b, c, ca as two triangles
      add(ab, *c, ca);
    }
  }
  moment += moment_S - 3.0 * six_volume * apex;
  six_volume += six_volume_clipped;
  SubmergedVolume out;
  out.volume = six_volume / 6.0;
  if (out.volume <= 0) return {};
  out.centroid_B = apex + moment / (4.0 * six_volume);
  return out;
}

}  // namespace avalon
