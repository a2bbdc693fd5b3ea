// MeshHull: exact partial submersion of a closed triangle mesh.
//
// The submerged part is the mesh clipped by the water plane. Its volume and centroid are summed
// from signed tetrahedra fanned to a point on the plane: each triangle, clipped to the part below
// the surface (a triangle or a quadrilateral), closes a tetrahedron or two with that point, and
// the lid the plane cuts through the hull adds nothing because the point lies in it. The result is
// exact for the polyhedron and continuous through the surface, so a body floats, surfaces and
// rights itself as its geometry says. When the bounding sphere is wholly below (or above) the
// surface the precomputed full volume (or nothing) is returned at once.
#pragma once

#include <vector>

#include "avalon/geometry/triangle_mesh.h"
#include "avalon/hull.h"
#include "avalon/types.h"

namespace avalon {

class MeshHull final : public Hull {
 public:
  /// @param mesh_B a valid mesh (LoadMesh / ValidateMesh) in the Bullet body frame B: metres,
  ///   B's axes, origin at the body's centre of mass (TranslateMesh by minus the CG first).
  /// Throws std::invalid_argument for an empty mesh or a non-positive volume.
  explicit MeshHull(const TriangleMesh& mesh_B);

  /// Volume when fully submerged [m^3].
  double volume() const override { return full_.volume; }
  /// Centre of buoyancy when fully submerged [m], B.
  Vector3 centroid_B() const override { return full_.centroid_B; }
  int triangle_count() const { return int(triangles_.size()); }

  /// The part below the free surface for the pose R_WB, p_WoBo_W; volume [m^3] and centroid [m]
  /// in B (centroid_B is zero when volume is 0). Does not throw or allocate. Not reentrant: it
  /// uses the hull's scratch space, so one hull serves one body stepped from one thread.
  SubmergedVolume Submerged(const Matrix3& R_WB, const Vector3& p_WoBo_W,
                            const Water& water) const override;

  /// The same with the surface given directly in B: a point is submerged where
  /// depth(p) = down_B · p + depth_of_origin > 0 (down_B a unit vector, depth_of_origin [m]).
  SubmergedVolume SubmergedBelowPlane(const Vector3& down_B, double depth_of_origin) const;

 private:
  // Per triangle (a, b, c), for the wholly submerged ones: D = a·(b×c), N = (b-a)×(c-a) and
  // S = a+b+c, so that the tetrahedron with apex P costs one dot product: d = D - P·N.
  struct TrianglePrecomputed {
    Vector3 normal;  // N
    Vector3 sum;     // S
    double triple;   // D
  };
  std::vector<Vector3> vertices_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<TrianglePrecomputed> precomputed_;
  SubmergedVolume full_;
  Vector3 sphere_center_B_;
  double sphere_radius_;
  mutable std::vector<double> depth_;  ///< per-vertex depth, scratch for Submerged
};

}  // namespace avalon
