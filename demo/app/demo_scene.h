// The demo's render scene: the docking scene of demo/render (seabed, submarine, DSRV, tower,
// floodlights) laid out on the scenario's seabed, the vehicles placed from the simulation, and
// a pool of extra vehicle models for the remote entities an instructor station draws.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "avalon/dis/listener.h"
#include "render/docking_scene.h"
#include "render/instruments.h"
#include "render/scene.h"

namespace avalon {

/// The instructor station's row for a remote entity heard at station time now [s]: its PDU
/// fields, how long since its last PDU, and its Ghost error (displayed pose to the pure
/// dead-reckoned one, i.e. the correction still being blended in; 0 without a ghost).
RemoteEntityRow MakeRemoteEntityRow(const RemoteEntity& entity, const Ghost* ghost, double now);

class DemoScene {
 public:
  /// Remote entities of each kind (DSRV, submarine, other) drawn at once.
  static constexpr std::size_t kRemotePerKind = 6;

  /// Builds the scene from mesh_dir (primitives for missing meshes) around the submarine at mesh
  /// pose X_W_submarine, with the seabed's top at seabed_depth [m] below the surface (world z up,
  /// the surface at z = 0). Throws ConfigError if a mesh file exists but cannot be read.
  DemoScene(const std::string& mesh_dir, double seabed_depth,
            const Eigen::Isometry3d& X_W_submarine);

  /// Places the DSRV (with its lamps) and the submarine at their mesh-frame poses in W.
  void Place(const Eigen::Isometry3d& X_W_dsrv, const Eigen::Isometry3d& X_W_submarine);
  /// Instructor station: shows the remote entities (poses in NED, R_WN the NED axes in W) instead
  /// of local vehicles: DSRVs as the DSRV (the first one carries the floodlights), submarines as
  /// the submarine, anything else as a grey box. Returns how many are drawn.
  int PlaceRemote(const std::vector<RemoteEntity>& entities, const Eigen::Matrix3d& R_WN);
  /// Shows a second submarine (the rescue mission's mother) at its mesh-frame pose in W, with
  /// the first model of the remote pool.
  void PlaceMother(const Eigen::Isometry3d& X_W_mother);
  /// Hides every vehicle (before anything has been received).
  void HideVehicles();

  RenderScene& scene() { return scene_; }
  const DockingSceneIds& ids() const { return ids_; }
  /// True when a mesh was missing and a primitive stand-in was drawn.
  bool used_primitives() const { return used_primitives_; }
  /// Pose of the first DSRV and submarine shown (for the cameras).
  const Eigen::Isometry3d& dsrv_pose() const { return dsrv_pose_; }
  const Eigen::Isometry3d& submarine_pose() const { return submarine_pose_; }

 private:
  void PlaceDsrvModel(const Eigen::Isometry3d& X_W_dsrv);

  RenderScene scene_;
  DockingSceneIds ids_;
  bool used_primitives_ = false;
  std::vector<ObjectId> remote_dsrvs_, remote_submarines_, remote_others_;
  Eigen::Isometry3d dsrv_pose_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d submarine_pose_ = Eigen::Isometry3d::Identity();
};

}  // namespace avalon
