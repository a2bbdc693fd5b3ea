#include "demo_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/mesh.h"

namespace avalon {

RemoteEntityRow MakeRemoteEntityRow(const RemoteEntity& entity, const Ghost* ghost, double now) {
  constexpr double kRadToDeg = 180.0 / M_PI;
  RemoteEntityRow row;
  row.marking = std::string(entity.Marking());
  const EntityType& t = entity.type;
  char type[48];
  std::snprintf(type, sizeof type, "%u:%u:%u:%u:%u:%u:%u", unsigned(t.kind), unsigned(t.domain),
                unsigned(t.country), unsigned(t.category), unsigned(t.subcategory),
                unsigned(t.specific), unsigned(t.extra));
  row.entity_type = type;
  row.north = entity.position_ned.x();
  row.east = entity.position_ned.y();
  row.depth = entity.position_ned.z();
  row.roll_deg = entity.attitude.roll * kRadToDeg;
  row.pitch_deg = entity.attitude.pitch * kRadToDeg;
  row.heading_deg = std::fmod(entity.attitude.yaw * kRadToDeg + 360.0, 360.0);
  if (row.heading_deg >= 359.95) row.heading_deg = 0;  // not "360.0" at 0.1 deg
  row.speed = entity.velocity_ned.norm();
  row.dead_reckoning = std::string(ToString(entity.algorithm));
  row.since_heard = std::max(0.0, now - entity.last_update_time);
  if (ghost != nullptr && ghost->has_state()) {
    row.ghost_error = (ghost->Pose(now).location_E - ghost->RawPose(now).location_E).norm();
  }
  return row;
}

DemoScene::DemoScene(const std::string& mesh_dir, double seabed_depth,
                     const Eigen::Isometry3d& X_W_submarine) {
  DockingSceneSettings settings;
  settings.mesh_dir = mesh_dir;
  ids_ = BuildDockingScene(&scene_, settings, &used_primitives_);

  // The scene builder lays the seabed, tower and seabed light out around its default submarine
  // (bow to +x, seabed at its own depth). Carry that layout to the scenario's submarine: turn it
  // about the vertical and move it across to the real boat, and put the seabed at the scenario's
  // depth.
  const Eigen::Isometry3d X_default = DefaultSubmarinePose();
  const Eigen::Vector3d forward = X_W_submarine.linear().col(0);
  const double yaw = std::atan2(forward.y(), forward.x());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector2d shift =
      X_W_submarine.translation().head<2>() - (T.linear() * X_default.translation()).head<2>();
  const double dz = -seabed_depth - scene_.object(ids_.seabed).X_WO.translation().z();
  T.translation() = Eigen::Vector3d(shift.x(), shift.y(), dz);
  for (ObjectId id : {ids_.seabed, ids_.tower, ids_.light_post}) {
    scene_.SetPose(id, T * scene_.object(id).X_WO);
  }

  // Extra models for an instructor station's remote entities, hidden until used.
  const RenderObject dsrv = scene_.object(ids_.dsrv);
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
  Place(scene_.object(ids_.dsrv).X_WO, X_W_submarine);
}

void DemoScene::PlaceDsrvModel(const Eigen::Isometry3d& X_W_dsrv) {
  // The floodlights hang on ids_.dsrv, so it moves with the drawn model even when hidden.
  PlaceDsrv(&scene_, ids_, X_W_dsrv);
  dsrv_pose_ = X_W_dsrv;
}

void DemoScene::Place(const Eigen::Isometry3d& X_W_dsrv, const Eigen::Isometry3d& X_W_submarine) {
  PlaceDsrvModel(X_W_dsrv);
  PlaceSubmarine(&scene_, ids_, X_W_submarine);
  submarine_pose_ = X_W_submarine;
}

void DemoScene::PlaceMother(const Eigen::Isometry3d& X_W_mother) {
  scene_.SetPose(remote_submarines_.front(), X_W_mother);
  scene_.SetVisible(remote_submarines_.front(), true);
}

void DemoScene::HideVehicles() {
  scene_.SetVisible(ids_.dsrv, false);
  scene_.SetVisible(ids_.lamps, false);
  scene_.SetVisible(ids_.submarine, false);
  scene_.SetVisible(ids_.seat_ring, false);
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
        scene_.SetVisible(ids_.dsrv, true);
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
        PlaceSubmarine(&scene_, ids_, X);
        scene_.SetVisible(ids_.submarine, true);
        scene_.SetVisible(ids_.seat_ring, true);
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
