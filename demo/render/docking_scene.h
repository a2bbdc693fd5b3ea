// The docking demo's scene: seabed, submarine (the DISSUB), DSRV, reference tower and floodlights,
// built from the OFF meshes in assets/meshes/ (or from primitive shapes when asked or when a mesh
// file is missing).
#pragma once

#include <string>

#include <Eigen/Geometry>

#include "render/scene.h"

namespace avalon {

/// The objects of the docking scene, for per-frame pose updates.
struct DockingSceneIds {
  ObjectId seabed = 0;
  ObjectId submarine = 0;
  ObjectId dsrv = 0;
  ObjectId tower = 0;
  ObjectId lamps = 0;  ///< the floodlight housings, moved with the DSRV
};

/// How to build the docking scene. Meshes use the asset convention: x forward, y port, z up [m].
struct DockingSceneSettings {
  /// Folder with dsrv.off, submarine.off, seabed.off, tower.off, light.off; empty: primitives only.
  std::string mesh_dir;
  /// Orientation of the mesh frame in the world, for a world that is not z-up (identity if it is).
  Eigen::Matrix3d R_W_mesh = Eigen::Matrix3d::Identity();
  /// Floodlight pair on the DSRV's bow and one under its mating skirt, in the DSRV mesh frame.
  bool floodlights = true;
};

/// Builds the scene; objects start at the demo's initial layout (submarine on the seabed, DSRV
/// above its aft hatch). Throws avalon::ConfigError if a mesh file exists but cannot be read.
/// Sets *used_primitives (if given) to true when any mesh fell back to a primitive shape.
DockingSceneIds BuildDockingScene(RenderScene* scene, const DockingSceneSettings& settings,
                                  bool* used_primitives = nullptr);

/// Places the DSRV (and its lamps) at pose X_W_dsrv of its mesh frame in the world.
void PlaceDsrv(RenderScene* scene, const DockingSceneIds& ids, const Eigen::Isometry3d& X_W_dsrv);

/// The demo's initial layout in a z-up world [m]: seabed at z = -40, submarine resting on it with
/// its bow to +x, DSRV 12 m above and 20 m astern of the submarine's mating hatch.
Eigen::Isometry3d DefaultSubmarinePose();
Eigen::Isometry3d DefaultDsrvPose();

/// Merges part (transformed by X_into_part) into a mesh: composite primitives are one mesh.
void AppendMesh(MeshData* into, const MeshData& part, const Eigen::Affine3f& X_into_part);

}  // namespace avalon
