#include "demo_scene.h"

#include <fstream>

#include "render/mesh.h"

namespace avalon {
namespace {

bool FileExists(const std::string& path) { return std::ifstream(path).good(); }

Eigen::Isometry3d Translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

// The reference tower stands on the seabed abeam of the submarine's stern quarter, where the
// render scene puts it (demo/render/docking_scene.cc).
constexpr double kTowerX = -60.0, kTowerY = 45.0;

}  // namespace

DemoScene::DemoScene(const std::string& mesh_dir, double seabed_depth) {
  DockingSceneSettings settings;
  settings.mesh_dir = mesh_dir;
  ids_ = BuildDockingScene(&scene_, settings);
  dsrv_visual_ = ids_.dsrv;
  // The asset generator writes the DSRV's render mesh as dsrv_render.off (dsrv_hull.off is the
  // physics hull); the scene builder looks for dsrv.off, so draw the render mesh in its place.
  const std::string dsrv_render = mesh_dir + "/dsrv_render.off";
  if (!mesh_dir.empty() && !FileExists(mesh_dir + "/dsrv.off") && FileExists(dsrv_render)) {
    const MeshId mesh = scene_.AddMesh(LoadMesh(dsrv_render));
    dsrv_visual_ = scene_.AddObject(mesh, scene_.object(ids_.dsrv).material);
    scene_.SetVisible(ids_.dsrv, false);
  }
  used_primitives_ = mesh_dir.empty() || dsrv_visual_ == ids_.dsrv;
  for (const char* file : {"seabed.off", "submarine.off", "tower.off", "light.off"}) {
    if (!FileExists(mesh_dir + "/" + file)) used_primitives_ = true;
  }
  scene_.SetPose(ids_.seabed, Translation(0, 0, -seabed_depth));
  scene_.SetPose(ids_.tower, Translation(kTowerX, kTowerY, -seabed_depth));

  // Extra models for an instructor station's remote entities, hidden until used.
  const RenderObject dsrv = scene_.object(dsrv_visual_);
  const RenderObject submarine = scene_.object(ids_.submarine);
  const MeshId box = scene_.AddMesh(MakeBox(Eigen::Vector3f(2.0f, 1.0f, 1.0f)));
  Material grey;
  grey.albedo = {0.5f, 0.5f, 0.5f};
  for (std::size_t i = 0; i < kRemotePerKind; ++i) {
    remote_dsrvs_.push_back(scene_.AddObject(dsrv.mesh, dsrv.material));
    remote_submarines_.push_back(scene_.AddObject(submarine.mesh, submarine.material));
    remote_others_.push_back(scene_.AddObject(box, grey));
  }
  for (const auto* pool : {&remote_dsrvs_, &remote_submarines_, &remote_others_}) {
    for (ObjectId id : *pool) scene_.SetVisible(id, false);
  }
  dsrv_pose_ = scene_.object(ids_.dsrv).X_WO;
  submarine_pose_ = scene_.object(ids_.submarine).X_WO;
}

void DemoScene::PlaceDsrvModel(const Eigen::Isometry3d& X_W_dsrv) {
  // The floodlights hang on ids_.dsrv, so it moves with the drawn model even when hidden.
  PlaceDsrv(&scene_, ids_, X_W_dsrv);
  scene_.SetPose(dsrv_visual_, X_W_dsrv);
  dsrv_pose_ = X_W_dsrv;
}

void DemoScene::Place(const Eigen::Isometry3d& X_W_dsrv, const Eigen::Isometry3d& X_W_submarine) {
  PlaceDsrvModel(X_W_dsrv);
  scene_.SetPose(ids_.submarine, X_W_submarine);
  submarine_pose_ = X_W_submarine;
}

void DemoScene::HideVehicles() {
  scene_.SetVisible(dsrv_visual_, false);
  scene_.SetVisible(ids_.lamps, false);
  scene_.SetVisible(ids_.submarine, false);
  for (const auto* pool : {&remote_dsrvs_, &remote_submarines_, &remote_others_}) {
    for (ObjectId id : *pool) scene_.SetVisible(id, false);
  }
}

int DemoScene::PlaceRemote(const std::vector<RemoteEntity>& entities, const Eigen::Matrix3d& R_WN) {
  HideVehicles();
  std::size_t dsrvs = 0, submarines = 0, others = 0;
  int drawn = 0;
  for (const RemoteEntity& e : entities) {
    const Eigen::Isometry3d X = [&] {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      // R_NS → R_WS, then SNAME → mesh frame (FLU): diag(1, −1, −1).
      pose.linear() = R_WN * e.R_NS * Eigen::Vector3d(1, -1, -1).asDiagonal();
      pose.translation() = R_WN * e.position_ned;
      return pose;
    }();
    if (e.type == kDsrvEntityType) {
      if (dsrvs == 0) {
        PlaceDsrvModel(X);
        scene_.SetVisible(dsrv_visual_, true);
        scene_.SetVisible(ids_.lamps, true);
        ++dsrvs;
      } else if (dsrvs <= kRemotePerKind) {
        const ObjectId id = remote_dsrvs_[dsrvs++ - 1];
        scene_.SetPose(id, X);
        scene_.SetVisible(id, true);
      } else {
        continue;
      }
    } else if (e.type == kSubmarineEntityType) {
      if (submarines == 0) {
        scene_.SetPose(ids_.submarine, X);
        scene_.SetVisible(ids_.submarine, true);
        submarine_pose_ = X;
        ++submarines;
      } else if (submarines <= kRemotePerKind) {
        const ObjectId id = remote_submarines_[submarines++ - 1];
        scene_.SetPose(id, X);
        scene_.SetVisible(id, true);
      } else {
        continue;
      }
    } else if (others < kRemotePerKind) {
      const ObjectId id = remote_others_[others++];
      scene_.SetPose(id, X);
      scene_.SetVisible(id, true);
    } else {
      continue;
    }
    ++drawn;
  }
  return drawn;
}

}  // namespace avalon
