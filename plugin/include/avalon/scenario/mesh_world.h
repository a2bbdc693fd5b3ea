// The docking world's collision shapes made from the OFF meshes (issue 12): the DSRV's hull,
// skirt and shroud, and the submarine's hull, sail, planes, rudders and hatch seats.
//
// Design (measured in tests/benchmarks/mesh_world_benchmark.cc, figures in docs/docking.md):
// contact is only possible at the skirt rim, the seats and the outer surfaces, so the DSRV is a
// compound of few convex pieces, not HACD's ~120: the convex hull of the hull shell (its thruster
// tunnels filled: nothing enters them), the skirt ring cut into `skirt_sectors` convex sectors
// (its rim face and outer wall exact, the opening kept open), and the convex hull of the shroud.
// The submarine's shells are each convex (hull, sail, planes, rudders; a seat's hull closes only
// the hatch opening, inside the rim's reach), so its exact shape is a compound of their convex
// hulls, far cheaper against the DSRV than its BVH triangle mesh (which `submarine_bvh` selects
// for comparison). Hull points are shrunk by the collision margin (btConvexHullComputer) and the
// margin added back, so each piece's surface is the mesh's to within the rounding of its edges.
//
// Frames: the DSRV shape is in its Bullet body frame B (origin at the centre of mass); the
// submarine's in its SNAME frame S (x forward, y starboard, z down; origin O), the body frame of
// the static or kinematic submarine. Meshes are given in S from O.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <LinearMath/btScalar.h>

#include "avalon/geometry/triangle_mesh.h"
#include "avalon/types.h"

class btCollisionShape;
class btCompoundShape;
class btConvexShape;
class btStridingMeshInterface;

namespace avalon {

/// How far outside a shell's bounding box a feature point may lie and still name it [m].
constexpr double kPartTolerance = 0.5;

struct MeshWorldSettings {
  int skirt_sectors = 8;       ///< convex pieces of the skirt ring, >= 3
  double margin = 0.01;        ///< Bullet collision margin of each piece [m]
  bool polyhedral = false;     ///< Bullet's polyhedral contact clipping (slower; not needed)
  bool submarine_bvh = false;  ///< the submarine as its exact BVH triangle mesh instead
};

/// What the DSRV's skirt looks like in S: the rim face for classifying contact points.
struct RimGeometry {
  Vector3 center_S = Vector3::Zero();  ///< centre of the rim face [m], S from O
  Vector3 axis_S = Vector3::UnitZ();   ///< unit, out of the skirt, S
  double inner_radius = 0;             ///< [m]
  double outer_radius = 0;             ///< [m]
};

struct DockingShapes {
  DockingShapes();
  ~DockingShapes();
  DockingShapes(DockingShapes&&) noexcept;
  DockingShapes& operator=(DockingShapes&&) noexcept;

  std::unique_ptr<btCompoundShape> dsrv;  ///< B frame
  int dsrv_hull_child = 0;                ///< the hull piece, for the clearance
  int dsrv_skirt_first = 0, dsrv_skirt_count = 0;
  RimGeometry rim;                              ///< measured from the skirt shell
  std::unique_ptr<btCollisionShape> submarine;  ///< S frame (compound, or BVH)
  /// Convex pieces of the submarine other than its seats (S frame, identity placement): the
  /// hull–hull clearance is measured against these.
  std::vector<btConvexShape*> submarine_clearance;
  /// The vertices of the submarine's hull shell (its largest), S: the resting boat's keel is
  /// its lowest point; planes and rudders below it are taken as dug into the bed.
  std::vector<Vector3> submarine_hull_points;
  /// Each seat's face as the mesh has it (S): the centre given, moved along the seat's outward
  /// normal (−z in S) to the seat shell's farthest vertex. Contact points are classified against
  /// these; the guidance aims at the features' seats.
  std::vector<Vector3> seat_faces_S;
  int submarine_pieces = 0;  ///< convex children (0 for the BVH)
  std::vector<std::unique_ptr<btCollisionShape>> owned;
  std::vector<btScalar> bvh_vertices;
  std::vector<int> bvh_indices;
  std::unique_ptr<btStridingMeshInterface> bvh_interface;
};

/// What BuildDockingShapes throws when a mesh lacks a part the features name (the DSRV's skirt
/// shell at the rim centre, a submarine seat shell at a seat centre): which mesh, so that the
/// caller can name the file and line that gave it.
class MissingMeshPart : public std::invalid_argument {
 public:
  enum class Mesh { kDsrv, kSubmarine };
  MissingMeshPart(Mesh mesh, const std::string& message)
      : std::invalid_argument(message), mesh_(mesh) {}
  Mesh mesh() const { return mesh_; }

 private:
  Mesh mesh_;
};

/// Builds both shapes. `dsrv_S` is the DSRV mesh in S from O (the vehicle's reference point),
/// `R_BS` and `cg_S` the vehicle's body axes and centre of gravity; `rim_center_S` and
/// `rim_axis_S` name where the skirt is (features.toml); `submarine_S` is the submarine mesh in
/// its S from O, `seat_centers_S` its seat faces' centres (each seat shell is the shell nearest
/// one of them). The skirt shell must hold the rim centre and each seat shell its seat centre
/// within its bounds (kPartTolerance); a shell found elsewhere, or the largest shell (the hull),
/// is no part. Throws MissingMeshPart when a mesh lacks the parts named, std::invalid_argument for
/// bad settings or a piece too thin to be convex.
DockingShapes BuildDockingShapes(const TriangleMesh& dsrv_S, const Matrix3& R_BS,
                                 const Vector3& cg_S, const Vector3& rim_center_S,
                                 const Vector3& rim_axis_S, const TriangleMesh& submarine_S,
                                 const std::vector<Vector3>& seat_centers_S,
                                 const MeshWorldSettings& settings = {});

}  // namespace avalon
