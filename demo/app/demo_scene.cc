#include "demo_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/mesh.h"

namespace avalon {

void FillRemoteEntityRow(const RemoteEntity& entity, const Ghost* ghost, double now,
                         RemoteEntityRow* row) {
  constexpr double kRadToDeg = 180.0 / M_PI;
  // assign() into the row's strings keeps their storage: refilled every frame, a row allocates
  // only the first time.
  row->marking.assign(entity.Marking());
  const EntityType& t = entity.type;
  char type[48];
  std::snprintf(type, sizeof type, "%u:%u:%u:%u:%u:%u:%u", unsigned(t.kind), unsigned(t.domain),
                unsigned(t.country), unsigned(t.category), unsigned(t.subcategory),
                unsigned(t.specific), unsigned(t.extra));
  row->entity_type.assign(type);
  row->north = entity.position_ned.x();
  row->east = entity.position_ned.y();
  row->depth = entity.position_ned.z();
  row->roll_deg = entity.attitude.roll * kRadToDeg;
  row->pitch_deg = entity.attitude.pitch * kRadToDeg;
  row->heading_deg = std::fmod(entity.attitude.yaw * kRadToDeg + 360.0, 360.0);
  if (row->heading_deg >= 359.95) row->heading_deg = 0;  // not "360.0" at 0.1 deg
  row->speed = entity.velocity_ned.norm();
  row->dead_reckoning.assign(ToString(entity.algorithm));
  row->since_heard = std::max(0.0, now - entity.last_update_time);
  // The displayed pose's distance from the pure dead-reckoned one, without dead-reckoning again.
  row->ghost_error = ghost != nullptr && ghost->has_state() ? ghost->PositionCorrection(now) : 0.0;
}

RemoteEntityRow MakeRemoteEntityRow(const RemoteEntity& entity, const Ghost* ghost, double now) {
  RemoteEntityRow row;
  FillRemoteEntityRow(entity, ghost, now, &row);
  return row;
}

void FillInstructorPanel(const DisListener& listener, double now, InstrumentPanel* panel) {
  panel->instructor_station = true;
  const std::vector<RemoteEntity>& entities = listener.entities();
  // Rows are kept and refilled in place (resize only adds rows when more entities are heard).
  panel->remote_entities.resize(entities.size());
  for (std::size_t i = 0; i < entities.size(); ++i) {
    FillRemoteEntityRow(entities[i], &listener.ghost(i), now, &panel->remote_entities[i]);
  }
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

  // Markers for an instructor station's remote entities beyond the first DSRV and submarine:
  // low-poly ellipsoids filling the models' bounding boxes (mesh frame), and a box for others.
  auto marker = [this](MeshId model) {
    Eigen::AlignedBox3f box;
    for (const Eigen::Vector3f& p : scene_.meshes()[model].positions) box.extend(p);
    MeshData mesh = MakeEllipsoid(0.5f * box.sizes(), 12, 6);
    for (Eigen::Vector3f& p : mesh.positions) p += box.center();
    return scene_.AddMesh(std::move(mesh));
  };
  const RenderObject& dsrv = scene_.object(ids_.dsrv);
  const RenderObject& submarine = scene_.object(ids_.submarine);
  // The markers glow a little (as the seat ring does), so that a Ghost reads at range in the
  // dim water whether or not a floodlight reaches it.
  Material dsrv_paint = dsrv.material, hull = submarine.material;
  dsrv_paint.emissive = hull.emissive = 0.4f;
  const MeshId dsrv_marker = marker(dsrv.mesh), submarine_marker = marker(submarine.mesh);
  Material grey;
  grey.albedo = {0.75f, 0.75f, 0.7f};
  grey.emissive = 0.4f;
  marker_batches_[0] = scene_.AddInstanceBatch(dsrv_marker, dsrv_paint);
  marker_batches_[1] = scene_.AddInstanceBatch(submarine_marker, hull);
  marker_batches_[2] =
      scene_.AddInstanceBatch(scene_.AddMesh(MakeBox(Eigen::Vector3f(2.0f, 1.0f, 1.0f))), grey);
  // The rescue mission's mother: the submarine's model again, hidden until placed.
  mother_ = scene_.AddObject(submarine.mesh, submarine.material);
  scene_.SetVisible(mother_, false);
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
  scene_.SetPose(mother_, X_W_mother);
  scene_.SetVisible(mother_, true);
}

void DemoScene::HideVehicles() {
  scene_.SetVisible(ids_.dsrv, false);
  scene_.SetVisible(ids_.lamps, false);
  scene_.SetVisible(ids_.submarine, false);
  scene_.SetVisible(ids_.seat_ring, false);
  scene_.SetVisible(mother_, false);
  for (std::vector<Eigen::Isometry3f>& poses : marker_poses_) poses.clear();
  for (std::size_t batch : marker_batches_) scene_.SetInstances(batch, {});
}

int DemoScene::PlaceRemote(const std::vector<RemoteEntity>& entities, const Eigen::Matrix3d& R_WN) {
  HideVehicles();
  bool dsrv_shown = false, submarine_shown = false;
  for (const RemoteEntity& e : entities) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    // R_NS → R_WS, then SNAME → mesh frame (FLU): diag(1, −1, −1).
    X.linear() = R_WN * e.R_NS * Eigen::Vector3d(1, -1, -1).asDiagonal();
    X.translation() = R_WN * e.position_ned;
    if (e.type == kDsrvEntityType && !dsrv_shown) {
      PlaceDsrvModel(X);
      scene_.SetVisible(ids_.dsrv, true);
      scene_.SetVisible(ids_.lamps, true);
      dsrv_shown = true;
    } else if (e.type == kSubmarineEntityType && !submarine_shown) {
      PlaceSubmarine(&scene_, ids_, X);
      scene_.SetVisible(ids_.submarine, true);
      scene_.SetVisible(ids_.seat_ring, true);
      submarine_pose_ = X;
      submarine_shown = true;
    } else {
      const int kind = e.type == kDsrvEntityType ? 0 : e.type == kSubmarineEntityType ? 1 : 2;
      marker_poses_[kind].push_back(X.cast<float>());
    }
  }
  int drawn = int(dsrv_shown) + int(submarine_shown);
  for (int kind = 0; kind < 3; ++kind) {
    scene_.SetInstances(marker_batches_[kind], marker_poses_[kind]);
    drawn += int(scene_.instance_batches()[marker_batches_[kind]].X_WO.size());
  }
  return drawn;
}

}  // namespace avalon
