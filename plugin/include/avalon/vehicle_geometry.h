// A vehicle's geometry, from the `[geometry]` table of its vehicle file (docs/vehicles.md): the
// mesh that is its collision shape and the shape of its buoyancy.
//
//   [geometry]
//   mesh = "../meshes/dsrv_hull.off"   # relative to the vehicle file
//   scale = 1.0                        # metres per mesh unit (optional, default 1)
//   axes = "FLU"                       # where the mesh file's x, y, z point (optional, "FLU")
//   origin = [0.0, 0.0, 0.0]           # the mesh origin from O [m], S (optional, zero)
//   free_flooding_volume = 23.1        # volume inside the mesh that floods [m^3] (optional, 0)
//   cache = "hacd-cache"               # folder of cached HACD pieces (optional; none if absent)
//   [geometry.decomposition]           # HACD settings (optional; ConvexDecompositionSettings)
//   concavity = 0.05
//
// Frames: the mesh is loaded into the vehicle's SNAME frame S (x forward, y starboard, z down)
// with its origin at `origin` from O; mesh_B() is the same mesh in the Bullet body frame B (origin
// at the centre of gravity, B's axes), the frame of the collision shape and the MeshHull.
//
// The check (LoadVehicle): the mesh's volume less `free_flooding_volume` must be the file's
// `[hydrostatics] displaced_volume` within 1 %, and the mesh's centroid its `center_of_buoyancy`
// within 1 % of the mesh's length (its largest extent); otherwise ConfigError at the line of the
// hydrostatics field. The action then takes the shape of the submerged part from the mesh (its
// wetted fraction and the shift of its centroid, hydrodynamics_action.h) and the totals from
// [hydrostatics]: the flooded volume is taken as spread uniformly through the mesh.
#pragma once

#include <filesystem>
#include <string>

#include "avalon/geometry/collision_shapes.h"
#include "avalon/geometry/mass_properties.h"
#include "avalon/geometry/triangle_mesh.h"
#include "avalon/types.h"

namespace avalon {

struct VehicleModel;

struct VehicleGeometry {
  MeshImport mesh;                            ///< the file's mesh, scale and axes (body_axes "FRD")
  Vector3 origin_S = Vector3::Zero();         ///< the mesh origin from O [m], S
  double free_flooding_volume = 0;            ///< [m^3], >= 0 and below the mesh's volume
  ConvexDecompositionSettings decomposition;  ///< HACD, with the cache folder (`cache`)
  std::string source;                         ///< the vehicle file
  int line = 0;                               ///< of the `mesh` field

  TriangleMesh mesh_S;    ///< the loaded mesh in S from O [m]
  SolidProperties solid;  ///< of mesh_S (volume [m^3], centroid in S from O [m])
  TriangleMesh mesh_B;    ///< the same in B, origin at the centre of gravity [m]
};

/// The vehicle's collision shape: HACD's convex pieces of mesh_B in a btCompoundShape (B frame),
/// read from `geometry.decomposition.cache_directory` when cached there, computed (and cached)
/// otherwise. Throws what DecomposeConvex throws.
OwnedShape MakeVehicleCollisionShape(const VehicleGeometry& geometry,
                                     const ConvexHullSettings& hull_settings = {});

}  // namespace avalon
