// The demo's render scene: the docking scene of demo/render (seabed, submarine, DSRV, tower,
// floodlights) laid out on the scenario's seabed, the vehicles placed from the simulation, and
// low-poly markers, drawn as instance batches, for the many remote entities an instructor station
// draws.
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
/// The same into an existing row, reusing its strings' storage (no allocation once filled).
void FillRemoteEntityRow(const RemoteEntity& entity, const Ghost* ghost, double now,
                         RemoteEntityRow* row);
/// The instructor station's panel: a row for each entity the listener holds, in its order, at
/// station time now [s] (the listener's clock). Nothing else: DIS does not send the propulsor,
/// thrusters or ballast, so the panel does not show them as zeros. Allocates only when more
/// entities are heard than ever before.
void FillInstructorPanel(const DisListener& listener, double now, InstrumentPanel* panel);

class DemoScene {
 public:
  /// Builds the scene from mesh_dir (primitives for missing meshes) around the submarine at mesh
  /// pose X_W_submarine, with the seabed's top at seabed_depth [m] below the surface (world z up,
  /// the surface at z = 0). Throws ConfigError if a mesh file exists but cannot be read.
  DemoScene(const std::string& mesh_dir, double seabed_depth,
            const Eigen::Isometry3d& X_W_submarine);

  /// Places the DSRV (with its lamps) and the submarine at their mesh-frame poses in W.
  void Place(const Eigen::Isometry3d& X_W_dsrv, const Eigen::Isometry3d& X_W_submarine);
  /// Instructor station: shows the remote entities (poses in NED, R_WN the NED axes in W) instead
  /// of local vehicles: the first DSRV as the DSRV (with the floodlights) and the first
  /// submarine as the submarine; every other one as a low-poly marker of its kind's size (an
  /// ellipsoid for DSRVs and submarines, a grey box for anything else), all markers of a kind in
  /// one instanced draw. Returns how many are drawn: all of them.
  int PlaceRemote(const std::vector<RemoteEntity>& entities, const Eigen::Matrix3d& R_WN);
  /// Shows a second submarine (the rescue mission's mother) at its mesh-frame pose in W, with
  /// the submarine's model.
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
  // Instance batches of markers: DSRVs, submarines, others; and their poses this frame.
  std::size_t marker_batches_[3] = {0, 0, 0};
  std::vector<Eigen::Isometry3f> marker_poses_[3];
  ObjectId mother_{};
  Eigen::Isometry3d dsrv_pose_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d submarine_pose_ = Eigen::Isometry3d::Identity();
};

}  // namespace avalon
