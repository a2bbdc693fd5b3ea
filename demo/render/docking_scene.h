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
  ObjectId lamps = 0;       ///< the floodlight housings, moved with the DSRV
  ObjectId light_post = 0;  ///< the thesis's underwater light on the seabed (light.off)
  ObjectId seat_ring = 0;   ///< the aft hatch seat, picked out in high-visibility paint
};

/// How to build the docking scene. Meshes use the asset convention: x forward, y port, z up [m].
struct DockingSceneSettings {
  /// Folder with dsrv_render.off (or dsrv.off), submarine_render.off (or submarine.off),
  /// seabed.off, tower.off and light.off; empty: primitive stand-ins only.
  std::string mesh_dir;
  /// Orientation of the mesh frame in the world, for a world that is not z-up (identity if it is).
  Eigen::Matrix3d R_W_mesh = Eigen::Matrix3d::Identity();
  /// Floodlight pair on the DSRV's bow, one under its mating skirt, and the seabed light's beam.
  bool floodlights = true;
};

/// Builds the scene; objects start at the demo's initial layout (submarine on the seabed, DSRV
/// above its aft hatch). Throws avalon::ConfigError if a mesh file exists but cannot be read.
/// Sets *used_primitives (if given) to true when any mesh fell back to a primitive shape.
DockingSceneIds BuildDockingScene(RenderScene* scene, const DockingSceneSettings& settings,
                                  bool* used_primitives = nullptr);

/// Places the DSRV (and its lamps) at pose X_W_dsrv of its mesh frame in the world.
void PlaceDsrv(RenderScene* scene, const DockingSceneIds& ids, const Eigen::Isometry3d& X_W_dsrv);
/// Places the submarine (and its painted seat ring) at pose X_W_submarine of its mesh frame.
void PlaceSubmarine(RenderScene* scene, const DockingSceneIds& ids,
                    const Eigen::Isometry3d& X_W_submarine);

/// The aft hatch seat (features.toml [[submarine.hatch_seats]] "aft") in the submarine's mesh
/// frame: centre of its flat top face [m], outward normal (up) and radii [m].
inline constexpr double kAftSeatX = -10.0;
inline constexpr double kSeatTopZ = 5.18;
inline constexpr double kSeatInnerRadius = 0.3175;  ///< hatch opening (25 in diameter)
inline constexpr double kSeatOuterRadius = 0.85;
/// The centre of the aft seat's face in W, for a submarine at X_W_submarine.
Eigen::Vector3d AftSeatCentre(const Eigen::Isometry3d& X_W_submarine);

/// The DSRV's mating skirt (features.toml [dsrv.skirt]) in the DSRV's mesh frame [m].
inline constexpr double kSkirtRimZ = -1.8;          ///< rim centre below the hull axis
inline constexpr double kSkirtInnerRadius = 0.675;  ///< clear opening of the rim

/// The demo's initial layout in a z-up world [m]: seabed at z = -40, submarine resting on it with
/// its bow to +x, DSRV 12 m above and 20 m astern of the submarine's aft hatch seat (x = -10 m).
Eigen::Isometry3d DefaultSubmarinePose();
Eigen::Isometry3d DefaultDsrvPose();

/// Merges part (transformed by X_into_part) into a mesh: composite primitives are one mesh.
void AppendMesh(MeshData* into, const MeshData& part, const Eigen::Affine3f& X_into_part);

}  // namespace avalon
