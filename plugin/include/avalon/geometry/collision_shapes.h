// Bullet collision shapes from meshes.
//
//   - dynamic bodies: a convex hull (MakeConvexHullShape) or, for concave parts such as the DSRV's
//     mating skirt and propulsor shroud, a compound of convex pieces from HACD
//     (DecomposeConvex + MakeCompoundShape), cached on disk so it is computed once;
//   - static bodies: the exact triangle mesh (MakeTriangleMeshShape, a btBvhTriangleMeshShape) or a
//     heightfield for terrain (MakeHeightfieldShape).
//
// The Bullet body frame is the body's centre of mass. Build a dynamic body's shape from a mesh
// already moved so its centre of mass is at the origin (TranslateMesh), or wrap a shape built in
// the mesh frame with RecenterShape(), which puts it in a btCompoundShape whose child transform
// moves the mesh frame's origin to minus the centre of mass.
//
// Bullet shapes do not own what they point to (children, vertex arrays, height data), so every
// factory returns an OwnedShape that keeps all of it alive: keep it as long as the body.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <LinearMath/btScalar.h>

#include "avalon/geometry/triangle_mesh.h"
#include "avalon/types.h"

class btCollisionShape;
class btStridingMeshInterface;

namespace avalon {

/// A Bullet collision shape together with everything it points to. Move-only.
class OwnedShape {
 public:
  OwnedShape();
  ~OwnedShape();
  OwnedShape(OwnedShape&&) noexcept;
  OwnedShape& operator=(OwnedShape&&) noexcept;
  OwnedShape(const OwnedShape&) = delete;
  OwnedShape& operator=(const OwnedShape&) = delete;

  /// The shape to give btRigidBody (null for a default-constructed OwnedShape).
  btCollisionShape* shape() const { return root_; }
  /// Number of convex children for a compound, 1 for any other shape, 0 when empty.
  int part_count() const { return part_count_; }

 private:
  friend struct OwnedShapeBuilder;
  // Declared so that destruction runs shapes first, then what they point into.
  std::vector<btScalar> scalars_;  // vertex or height data
  std::vector<int> indices_;       // triangle indices
  std::unique_ptr<btStridingMeshInterface> mesh_interface_;
  std::vector<std::unique_ptr<btCollisionShape>> children_;
  std::unique_ptr<OwnedShape> inner_;  // a shape wrapped by RecenterShape
  std::unique_ptr<btCollisionShape> owned_root_;
  btCollisionShape* root_ = nullptr;
  int part_count_ = 0;
};

struct ConvexHullSettings {
  /// Collision margin [m]. Bullet's convex hull puts it outside the points: the hull grows by it.
  double margin = 0.01;
  /// Keep at most this many hull points (btShapeHull reduction when the hull has more), >= 4.
  int max_points = 256;
};

/// The convex hull of the mesh's vertices (btConvexHullShape: interior points removed, polyhedral
/// features initialised for stable contacts).
OwnedShape MakeConvexHullShape(const TriangleMesh& mesh, const ConvexHullSettings& settings = {});

/// Parameters of HACD (Mamou & Ghorbel 2009, Debian's libHACD). Part of the cache key.
struct ConvexDecompositionSettings {
  int min_clusters = 2;  ///< stop merging at this many pieces, >= 1
  /// HACD's largest allowed concavity of a piece, > 0. HACD normalises the mesh's size before
  /// measuring it (the DSRV and the same mesh ×10 give 122 and 125 pieces); smaller keeps more of
  /// a concave shape. With the defaults the DSRV hull gives about 120 pieces and its skirt stays
  /// open (tests/geometry/assets_test.cc).
  double concavity = 0.05;
  int max_vertices_per_hull = 64;  ///< >= 4
  double compacity_weight = 1e-4;  ///< HACD's α
  double volume_weight = 0.0;      ///< HACD's β
  double connect_distance = 30.0;  ///< HACD's connection distance for disjoint parts
  /// Needed to keep the DSRV's skirt open: without it HACD closes the skirt's opening.
  bool add_extra_distance_points = true;
  bool add_face_points = true;
  /// Directory of cached decompositions; empty = no cache. Created if missing.
  std::filesystem::path cache_directory;
};

/// Convex pieces of a mesh, each a list of hull vertices [m] in the mesh frame.
struct ConvexDecomposition {
  std::vector<std::vector<Vector3>> pieces;
  bool from_cache = false;  ///< read from the cache rather than computed
  std::uint64_t key = 0;    ///< hash of mesh and settings: the cache entry's name
};

/// HACD decomposition, read from `settings.cache_directory` when an entry for this exact mesh and
/// these settings exists and is intact, otherwise computed and written there. A corrupt or
/// unreadable cache entry is recomputed and overwritten. Throws std::invalid_argument for invalid
/// settings and std::runtime_error when HACD fails.
ConvexDecomposition DecomposeConvex(const TriangleMesh& mesh,
                                    const ConvexDecompositionSettings& settings = {});

/// The cache key of a mesh and settings (FNV-1a 64 over vertices, triangles, settings and the cache
/// format version).
std::uint64_t ConvexDecompositionKey(const TriangleMesh& mesh,
                                     const ConvexDecompositionSettings& settings);

/// A btCompoundShape of one btConvexHullShape per piece (identity child transforms: the pieces
/// are already in the mesh frame).
OwnedShape MakeCompoundShape(const ConvexDecomposition& decomposition,
                             const ConvexHullSettings& settings = {});

/// The exact triangle mesh for a static body (btBvhTriangleMeshShape with a quantised BVH). Do not
/// use it on dynamic bodies: Bullet has no inertia or reliable contacts for concave dynamics.
OwnedShape MakeTriangleMeshShape(const TriangleMesh& mesh);

/// A regular grid of terrain heights.
struct HeightGrid {
  int columns = 0;                   ///< points along x, >= 2
  int rows = 0;                      ///< points along y, >= 2
  double spacing_x = 1.0;            ///< [m], > 0
  double spacing_y = 1.0;            ///< [m], > 0
  Vector3 origin = Vector3::Zero();  ///< position of point (0, 0) at height 0 [m]
  std::vector<double> heights;       ///< along +z [m], row-major: heights[row * columns + column]
};

/// Samples a terrain mesh (z up) on a grid of the given spacing covering its x-y bounds: each
/// point takes the highest surface of the mesh above it. Throws std::invalid_argument for a
/// non-positive spacing, and ConfigError (naming `source`) if some grid point has no surface
/// above or below it.
HeightGrid SampleHeightGrid(const TriangleMesh& terrain, double spacing, std::string_view source);

/// A heightfield (btHeightfieldTerrainShape, z up). Bullet centres the shape on its bounding box;
/// `*shape_center` receives where that centre is in the grid's frame [m]: place the static body's
/// origin there (world transform translation = grid placement + *shape_center). Throws
/// std::invalid_argument for a malformed grid or non-finite heights.
OwnedShape MakeHeightfieldShape(const HeightGrid& grid, Vector3* shape_center);

/// Wraps a shape built in the mesh frame for a body whose centre of mass is at `center_of_mass`
/// (mesh frame): a btCompoundShape with one child at translation -center_of_mass, so the body's
/// frame is the centre of mass as Bullet requires.
OwnedShape RecenterShape(OwnedShape shape, const Vector3& center_of_mass);

}  // namespace avalon
