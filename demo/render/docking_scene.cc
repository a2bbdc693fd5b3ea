#include "render/docking_scene.h"

#include <cmath>
#include <fstream>
#include <initializer_list>

namespace avalon {
namespace {

// Dimensions of the primitive stand-ins (docs/references.md): DSRV 15 m long, 2.4 m diameter;
// 688-class submarine 110 m long, 10 m beam.
constexpr float kDsrvHalfLength = 7.5f;
constexpr float kDsrvRadius = 1.2f;
constexpr float kSubHalfLength = 55.0f;
constexpr float kSubRadius = 5.0f;
constexpr double kSeabedZ = -40.0;
constexpr double kHatchX = kAftSeatX;  // the aft hatch seat, from the submarine's centre

Eigen::Affine3f Translation(float x, float y, float z) {
  return Eigen::Affine3f(Eigen::Translation3f(x, y, z));
}

MeshData PrimitiveDsrv() {
  MeshData mesh = MakeEllipsoid({kDsrvHalfLength, kDsrvRadius, kDsrvRadius}, 40, 16);
  // Mating skirt under the centre of the hull (rim at z = -1.8 as in features.toml), and the stern
  // shroud around the propulsor.
  AppendMesh(&mesh, MakeRing(float(kSkirtInnerRadius), 0.775f, 0.75f, 24),
             Translation(0.0f, 0.0f, float(kSkirtRimZ)));
  Eigen::Affine3f shroud = Translation(-kDsrvHalfLength + 0.3f, 0, 0);
  shroud.rotate(Eigen::AngleAxisf(float(M_PI) / 2, Eigen::Vector3f::UnitY()));
  AppendMesh(&mesh, MakeCylinder(0.9f, 0.8f, 24), shroud);
  AppendMesh(&mesh, MakeBox({1.2f, 0.08f, 0.6f}), Translation(-5.0f, 0, 1.4f));
  return mesh;
}

MeshData PrimitiveSubmarine() {
  MeshData mesh = MakeEllipsoid({kSubHalfLength, kSubRadius, kSubRadius}, 48, 20);
  AppendMesh(&mesh, MakeBox({4.5f, 0.9f, 3.5f}), Translation(22.0f, 0, kSubRadius + 2.5f));
  AppendMesh(&mesh, MakeBox({1.2f, 7.0f, 0.15f}), Translation(23.0f, 0, kSubRadius + 3.5f));
  AppendMesh(&mesh, MakeBox({2.5f, 0.2f, 4.0f}), Translation(-52.0f, 0, 0));
  AppendMesh(&mesh, MakeBox({2.5f, 4.0f, 0.2f}), Translation(-52.0f, 0, 0));
  // The rescue seats are drawn as their own object (the seat ring), in their own paint.
  return mesh;
}

MeshData PrimitiveTower() {
  MeshData mesh = MakeCylinder(1.5f, 30.0f, 24);
  AppendMesh(&mesh, MakeEllipsoid({5.0f, 5.0f, 3.0f}, 24, 12), Translation(0, 0, 31.0f));
  return mesh;
}

MeshData PrimitiveLamps() {
  MeshData mesh;
  for (float y : {0.9f, -0.9f}) {
    AppendMesh(&mesh, MakeBox({0.2f, 0.15f, 0.15f}), Translation(6.2f, y, -0.6f));
  }
  AppendMesh(&mesh, MakeBox({0.2f, 0.2f, 0.1f}), Translation(1.6f, 0, -1.25f));
  return mesh;
}

MeshData PrimitiveLightPost() {
  MeshData mesh = MakeCylinder(0.5f, 2.2f, 16);
  AppendMesh(&mesh, MakeEllipsoid({0.28f, 0.28f, 0.2f}, 12, 6), Translation(0, 0, 2.3f));
  return mesh;
}

// The first of the files that exists in dir (render meshes before physics meshes), or the
// primitive stand-in.
MeshData LoadOrPrimitive(const std::string& dir, std::initializer_list<const char*> files,
                         MeshData (*primitive)(), bool* used_primitive) {
  if (!dir.empty()) {
    for (const char* file : files) {
      const std::string path = dir + "/" + file;
      if (std::ifstream(path).good()) return LoadMesh(path);
    }
  }
  *used_primitive = true;
  return primitive();
}

}  // namespace

void AppendMesh(MeshData* into, const MeshData& part, const Eigen::Affine3f& X_into_part) {
  const auto base = static_cast<std::uint32_t>(into->positions.size());
  const Eigen::Matrix3f normal_matrix = X_into_part.linear().inverse().transpose();
  for (std::size_t i = 0; i < part.positions.size(); ++i) {
    into->positions.push_back(X_into_part * part.positions[i]);
    into->normals.push_back((normal_matrix * part.normals[i]).normalized());
  }
  for (std::uint32_t index : part.indices) into->indices.push_back(base + index);
}

Eigen::Isometry3d DefaultSubmarinePose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0, 0, kSeabedZ + kSubRadius + 0.3);
  return X;
}

Eigen::Isometry3d DefaultDsrvPose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() =
      DefaultSubmarinePose().translation() + Eigen::Vector3d(kHatchX - 20.0, 0, kSubRadius + 12.0);
  return X;
}

DockingSceneIds BuildDockingScene(RenderScene* scene, const DockingSceneSettings& settings,
                                  bool* used_primitives) {
  bool primitive = false;
  const std::string& dir = settings.mesh_dir;
  const MeshId seabed_mesh = scene->AddMesh(LoadOrPrimitive(
      dir, {"seabed.off"}, [] { return MakeTerrain(400.0f, 80, 1.5f); }, &primitive));
  const MeshId sub_mesh = scene->AddMesh(LoadOrPrimitive(
      dir, {"submarine_render.off", "submarine.off"}, PrimitiveSubmarine, &primitive));
  const MeshId dsrv_mesh = scene->AddMesh(
      LoadOrPrimitive(dir, {"dsrv_render.off", "dsrv.off"}, PrimitiveDsrv, &primitive));
  const MeshId tower_mesh =
      scene->AddMesh(LoadOrPrimitive(dir, {"tower.off"}, PrimitiveTower, &primitive));
  const MeshId post_mesh =
      scene->AddMesh(LoadOrPrimitive(dir, {"light.off"}, PrimitiveLightPost, &primitive));
  // The floodlight housings are not an asset: small lamp boxes where the DSRV's lights sit.
  const MeshId lamp_mesh = scene->AddMesh(PrimitiveLamps());
  if (used_primitives != nullptr) *used_primitives = primitive;

  Eigen::Isometry3d R = Eigen::Isometry3d::Identity();
  R.linear() = settings.R_W_mesh;
  auto in_world = [&R](const Eigen::Isometry3d& X_mesh) { return R * X_mesh; };

  // Materials chosen for contrast under water, where red goes first: a pale sand bed, a dark
  // but not black hull that the floodlights and the daylight still model, a high-visibility
  // seat ring, and a DSRV in light warm paint that stays distinct from the hull it lands on.
  Material sand;
  sand.albedo = {0.50f, 0.46f, 0.38f};
  sand.specular = 0.02f;
  Material hull;
  hull.albedo = {0.20f, 0.22f, 0.24f};
  hull.specular = 0.35f;
  hull.shininess = 30.0f;
  Material dsrv_paint;
  dsrv_paint.albedo = {1.0f, 0.86f, 0.55f};
  dsrv_paint.specular = 0.35f;
  dsrv_paint.shininess = 48.0f;
  Material rust;
  rust.albedo = {0.45f, 0.28f, 0.18f};
  rust.specular = 0.05f;
  Material lamp;
  lamp.albedo = {0.9f, 0.9f, 0.8f};
  lamp.emissive = 3.0f;
  Material seat_paint;  // white and yellow, as rescue seats are marked; a faint glow of its own
  seat_paint.albedo = {1.0f, 0.92f, 0.45f};
  seat_paint.specular = 0.2f;
  seat_paint.emissive = 0.35f;

  DockingSceneIds ids;
  Eigen::Isometry3d seabed = Eigen::Isometry3d::Identity();
  seabed.translation() = Eigen::Vector3d(0, 0, kSeabedZ);
  ids.seabed = scene->AddObject(seabed_mesh, sand, in_world(seabed));
  ids.submarine = scene->AddObject(sub_mesh, hull, in_world(DefaultSubmarinePose()));
  ids.dsrv = scene->AddObject(dsrv_mesh, dsrv_paint, in_world(DefaultDsrvPose()));
  Eigen::Isometry3d tower = Eigen::Isometry3d::Identity();
  tower.translation() = Eigen::Vector3d(-60.0, 45.0, kSeabedZ);
  ids.tower = scene->AddObject(tower_mesh, rust, in_world(tower));
  ids.lamps = scene->AddObject(lamp_mesh, lamp, in_world(DefaultDsrvPose()));
  // The aft hatch seat: a ring on the hull around the hatch, its top face at the seat face.
  // 2 cm proud of the face, so it never fights the asset mesh's own seat for the depth buffer.
  MeshData ring = MakeRing(float(kSeatInnerRadius) - 0.015f, float(kSeatOuterRadius), 0.32f, 48);
  for (Eigen::Vector3f& p : ring.positions) p += Eigen::Vector3f(0, 0, -0.3f);
  const MeshId ring_mesh = scene->AddMesh(std::move(ring));
  Eigen::Isometry3d seat = DefaultSubmarinePose();
  seat.translation() = AftSeatCentre(seat);
  ids.seat_ring = scene->AddObject(ring_mesh, seat_paint, in_world(seat));
  // The thesis's underwater light (light.off), on the seabed abeam of the aft hatch.
  Eigen::Isometry3d post = Eigen::Isometry3d::Identity();
  post.translation() = Eigen::Vector3d(kHatchX - 6.0, 16.0, kSeabedZ);
  Material post_paint;
  post_paint.albedo = {0.55f, 0.55f, 0.5f};
  post_paint.specular = 0.3f;
  ids.light_post = scene->AddObject(post_mesh, post_paint, in_world(post));

  if (settings.floodlights) {
    // Two bow floodlights aimed forward and down, and one under the skirt lighting the hatch.
    for (double y : {0.9, -0.9}) {
      SpotLight light;
      light.parent = ids.dsrv;
      light.p_OoL_O = Eigen::Vector3d(6.4, y, -0.6);
      light.direction_O = Eigen::Vector3d(1.0, 0.15 * y, -0.9);
      light.inner_angle = 0.30;
      light.outer_angle = 0.60;
      light.range = 18.0;
      scene->AddSpotLight(light);
    }
    SpotLight skirt;
    skirt.parent = ids.dsrv;
    skirt.p_OoL_O = Eigen::Vector3d(1.6, 0, -1.35);
    skirt.direction_O = Eigen::Vector3d(0.25, 0, -1.0);
    skirt.inner_angle = 0.45;
    skirt.outer_angle = 0.85;
    skirt.range = 10.0;
    skirt.colour = {0.8f, 0.85f, 0.9f};
    scene->AddSpotLight(skirt);
    // The underwater light's beam points up from its lens (features.toml [light]).
    SpotLight beacon;
    beacon.parent = ids.light_post;
    beacon.p_OoL_O = Eigen::Vector3d(0, 0, 2.45);
    beacon.direction_O = Eigen::Vector3d(0, 0, 1);
    beacon.inner_angle = 0.25;
    beacon.outer_angle = 0.5;
    beacon.range = 12.0;
    beacon.colour = {0.7f, 0.9f, 1.0f};
    scene->AddSpotLight(beacon);
  }
  return ids;
}

void PlaceDsrv(RenderScene* scene, const DockingSceneIds& ids, const Eigen::Isometry3d& X_W_dsrv) {
  scene->SetPose(ids.dsrv, X_W_dsrv);
  scene->SetPose(ids.lamps, X_W_dsrv);
}

void PlaceSubmarine(RenderScene* scene, const DockingSceneIds& ids,
                    const Eigen::Isometry3d& X_W_submarine) {
  scene->SetPose(ids.submarine, X_W_submarine);
  Eigen::Isometry3d X_W_seat = X_W_submarine;
  X_W_seat.translation() = AftSeatCentre(X_W_submarine);
  scene->SetPose(ids.seat_ring, X_W_seat);
}

Eigen::Vector3d AftSeatCentre(const Eigen::Isometry3d& X_W_submarine) {
  return X_W_submarine * Eigen::Vector3d(kAftSeatX, 0, kSeatTopZ);
}

}  // namespace avalon
