// Issue 3's physics checks, with the hydrodynamics action and Bullet: bodies whose buoyancy comes
// from clipping their mesh float at the Archimedes draft and right themselves; the DSRV rests on
// the seabed and is stopped by the submarine's hull.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "avalon/coefficients.h"
#include "avalon/effector.h"
#include "avalon/frames.h"
#include "avalon/geometry/collision_shapes.h"
#include "avalon/geometry/mass_properties.h"
#include "avalon/geometry/mesh_hull.h"
#include "avalon/geometry/triangle_mesh.h"
#include "avalon/hydrodynamics_action.h"
#include "avalon/water.h"
#include "geometry/mesh_factory.h"

namespace avalon {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kWaterDensity = 1025.0;

// Damping coefficients for the test bodies (no published values exist for a plain box): linear
// and quadratic on each axis, so that motions die out within the simulated time.
struct Damping {
  Vector6 linear = Vector6::Zero();     ///< -[Xu Yv Zw Kp Mq Nr], >= 0
  Vector6 quadratic = Vector6::Zero();  ///< -[Xu|u| ... Nr|r|], >= 0
};

std::vector<HydroTerm> DampingTerms(const Damping& damping) {
  static const char* kLinear[6] = {"Xu", "Yv", "Zw", "Kp", "Mq", "Nr"};
  static const char* kQuadratic[6] = {"Xu|u|", "Yv|v|", "Zw|w|", "Kp|p|", "Mq|q|", "Nr|r|"};
  std::vector<HydroTerm> terms;
  for (int i = 0; i < 6; ++i) {
    for (int kind = 0; kind < 2; ++kind) {
      const double value = kind == 0 ? damping.linear[i] : damping.quadratic[i];
      if (value == 0) continue;
      ParsedCoefficient parsed;
      std::string error;
      EXPECT_TRUE(ParseCoefficientName(kind == 0 ? kLinear[i] : kQuadratic[i], &parsed, &error))
          << error;
      parsed.term.coefficient *= -value;
      terms.push_back(parsed.term);
    }
  }
  return terms;
}

// A vehicle model from geometry alone: a body in the FLU frame B with its origin at its centre of
// mass (O = CG), buoyancy from the mesh, added mass from the equivalent ellipsoid.
VehicleModel ModelFromMesh(const TriangleMesh& mesh_B, const RigidMass& mass_B,
                           const Damping& damping) {
  VehicleModel model;
  model.name = "geometry test body";
  model.R_BS = RotationFromBodyAxes("FLU");
  const Matrix3 R_SB = model.R_BS.transpose();
  const SolidProperties solid = ComputeSolidProperties(mesh_B);
  model.mass.mass = mass_B.mass;
  model.mass.center_of_gravity = R_SB * mass_B.center;
  model.mass.inertia = R_SB * mass_B.inertia * R_SB.transpose();
  model.hydrostatics.displaced_volume = solid.volume;
  model.hydrostatics.center_of_buoyancy = R_SB * solid.centroid;
  const EquivalentEllipsoid ellipsoid = ComputeEquivalentEllipsoid(solid);
  model.added_mass.matrix = RotateSixByAxes(EllipsoidAddedMassOf(ellipsoid, kWaterDensity), R_SB);
  model.added_mass.reference_point = R_SB * ellipsoid.center;
  model.added_mass.absorption = AddedMassAbsorption::kHeave;
  model.terms = DampingTerms(damping);
  return model;
}

// A constant push along the body's x axis (forward), about O.
class ConstantThrust final : public Effector {
 public:
  explicit ConstantThrust(double force) : force_(force) {}
  std::string_view name() const override { return "constant_thrust"; }
  void Step(const EffectorContext&, EffectorOutput* out) override {
    out->AddForceAt(Vector3(force_, 0, 0), Vector3::Zero());
  }

 private:
  double force_;
};

// A z-up (or y-up) Bullet world with the free surface through the world origin.
class GeometryWorld {
 public:
  enum class Up { kZ, kY };

  explicit GeometryWorld(Up up = Up::kZ)
      : up_W_(up == Up::kZ ? Vector3::UnitZ() : Vector3::UnitY()) {
    world_.setGravity(ToBullet(Vector3(-9.81 * up_W_)));
    WaterSettings settings;
    settings.density = kWaterDensity;
    water_ = std::make_unique<Water>(settings, ToEigen(world_.getGravity()));
  }

  ~GeometryWorld() {
    for (auto& action : actions_) world_.removeAction(action.get());
    for (auto& body : bodies_) world_.removeRigidBody(body.get());
  }

  const Vector3& up_W() const { return up_W_; }
  const Water& water() const { return *water_; }
  btDiscreteDynamicsWorld& world() { return world_; }

  /// A rotation taking B's z (up in FLU) to the world's up.
  Matrix3 Upright() const {
    return up_W_.z() > 0 ? Matrix3::Identity()
                         : Eigen::AngleAxisd(-kPi / 2, Vector3::UnitX()).toRotationMatrix();
  }

  btRigidBody* AddStatic(OwnedShape shape, const Vector3& position_W) {
    btTransform X_WB;
    X_WB.setIdentity();
    X_WB.setOrigin(ToBullet(position_W));
    shapes_.push_back(std::make_unique<OwnedShape>(std::move(shape)));
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shapes_.back()->shape());
    info.m_startWorldTransform = X_WB;
    bodies_.push_back(std::make_unique<btRigidBody>(info));
    world_.addRigidBody(bodies_.back().get());
    return bodies_.back().get();
  }

  /// A dynamic body with a mesh hull and the hydrodynamics action.
  HydrodynamicsAction& AddVehicle(const TriangleMesh& mesh_B, const VehicleModel& model,
                                  OwnedShape shape, const Matrix3& R_WB, const Vector3& p_W) {
    btTransform X_WB;
    X_WB.setBasis(ToBullet(R_WB));
    X_WB.setOrigin(ToBullet(p_W));
    shapes_.push_back(std::make_unique<OwnedShape>(std::move(shape)));
    btRigidBody::btRigidBodyConstructionInfo info(btScalar(model.mass.mass), nullptr,
                                                  shapes_.back()->shape(), btVector3(1, 1, 1));
    info.m_startWorldTransform = X_WB;
    bodies_.push_back(std::make_unique<btRigidBody>(info));
    btRigidBody* body = bodies_.back().get();
    world_.addRigidBody(body);
    actions_.push_back(std::make_unique<HydrodynamicsAction>(body, model, *water_));
    actions_.back()->SetHull(std::make_unique<MeshHull>(mesh_B));
    world_.addAction(actions_.back().get());
    return *actions_.back();
  }

  void Step(double dt) { world_.stepSimulation(btScalar(dt), 1, btScalar(dt)); }

 private:
  Vector3 up_W_;
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_{&config_};
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_{&dispatcher_, &broadphase_, &solver_, &config_};
  std::unique_ptr<Water> water_;
  std::vector<std::unique_ptr<OwnedShape>> shapes_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<std::unique_ptr<HydrodynamicsAction>> actions_;
};

Matrix3 Basis(const btRigidBody& body) { return ToEigen(body.getWorldTransform().getBasis()); }
Vector3 Origin(const btRigidBody& body) { return ToEigen(body.getWorldTransform().getOrigin()); }

// Draft: depth of the deepest vertex [m].
double Draft(const TriangleMesh& mesh_B, const btRigidBody& body, const Water& water) {
  double deepest = -1e300;
  for (const Vector3& v : mesh_B.vertices) {
    deepest = std::max(deepest, water.Depth(Origin(body) + Basis(body) * v));
  }
  return deepest;
}

// ---------------------------------------------------------------------------------------------
// Floating bodies. Each runs at three substeps (Jolt's 1, 2, 4 substeps per 1/60 s frame) and in a
// z-up and a y-up world (Drake's rotated repeat).

struct FloatCase {
  double substep;
  GeometryWorld::Up up;
};

class Floating : public ::testing::TestWithParam<FloatCase> {};

std::string FloatCaseName(const ::testing::TestParamInfo<FloatCase>& info) {
  return std::string(info.param.up == GeometryWorld::Up::kZ ? "ZUp" : "YUp") + "Substeps" +
         std::to_string(int(std::lround(1.0 / (60 * info.param.substep))));
}

constexpr double kBoxDensity = 500.0;  // a softwood box: floats with 49 % of its depth submerged

Damping BodyDamping(double scale) {
  Damping d;
  d.linear << 2000, 2000, 12000, 2000, 4000, 2000;
  d.linear *= scale;
  d.quadratic << 500, 500, 2000, 500, 1000, 500;
  d.quadratic *= scale;
  return d;
}

TEST_P(Floating, BoxSettlesAtTheArchimedesDraft) {
  GeometryWorld world(GetParam().up);
  const Vector3 size(2.0, 1.0, 0.5);
  const TriangleMesh box = testing::MakeBox(size);
  const RigidMass mass = ComputeSolidProperties(box).Solid(kBoxDensity);
  const VehicleModel model = ModelFromMesh(box, mass, BodyDamping(1.0));
  // Released with its bottom just touching the surface.
  auto& action =
      world.AddVehicle(box, model, MakeConvexHullShape(box), world.Upright(), 0.25 * world.up_W());
  const double dt = GetParam().substep;
  for (double t = 0; t < 30; t += dt) world.Step(dt);
  // Archimedes: ρ_w T A = ρ_b h A  ⇒  T = h ρ_b / ρ_w = 0.2439 m.
  const double expected = size.z() * kBoxDensity / kWaterDensity;
  EXPECT_NEAR(Draft(box, *action.body(), world.water()), expected, 0.01 * expected);
  EXPECT_LT(ToEigen(action.body()->getLinearVelocity()).norm(), 1e-3);
}

TEST_P(Floating, CylinderSettlesAtTheArchimedesDraft) {
  // A log of radius r lying along x: the submerged circular segment of height T has area
  // r² acos((r - T)/r) - (r - T) √(2rT - T²) = (ρ_b / ρ_w) π r², solved by bisection.
  GeometryWorld world(GetParam().up);
  const double r = 0.5, length = 4.0;
  const TriangleMesh log = testing::MakeCylinder(r, length, 64);
  const RigidMass mass = ComputeSolidProperties(log).Solid(kBoxDensity);
  const VehicleModel model = ModelFromMesh(log, mass, BodyDamping(2.0));
  auto& action =
      world.AddVehicle(log, model, MakeConvexHullShape(log), world.Upright(), r * world.up_W());
  const double dt = GetParam().substep;
  for (double t = 0; t < 30; t += dt) world.Step(dt);
  const double target = kBoxDensity / kWaterDensity * kPi * r * r;
  double low = 0, high = 2 * r;
  for (int i = 0; i < 60; ++i) {
    const double T = 0.5 * (low + high);
    const double area = r * r * std::acos((r - T) / r) - (r - T) * std::sqrt(2 * r * T - T * T);
    (area < target ? low : high) = T;
  }
  const double expected = 0.5 * (low + high);
  EXPECT_NEAR(Draft(log, *action.body(), world.water()), expected, 0.01 * expected);
}

TEST_P(Floating, BoxReleasedOnItsSideRightsItself) {
  // On its side (the 1 m edge vertical) the box has a negative metacentric height:
  // KB + BM - KG = 0.244 + 0.5²/(12·0.488) - 0.5 = -0.21 m; flat it has +0.21 m.
  GeometryWorld world(GetParam().up);
  const Vector3 size(2.0, 1.0, 0.5);
  const TriangleMesh box = testing::MakeBox(size);
  const RigidMass mass = ComputeSolidProperties(box).Solid(kBoxDensity);
  const VehicleModel model = ModelFromMesh(box, mass, BodyDamping(1.0));
  const Matrix3 R_WB =
      world.Upright() * Eigen::AngleAxisd(80 * kPi / 180, Vector3::UnitX()).toRotationMatrix();
  auto& action = world.AddVehicle(box, model, MakeConvexHullShape(box), R_WB, Vector3::Zero());
  const double dt = GetParam().substep;
  for (double t = 0; t < 60; t += dt) world.Step(dt);
  // Stable: B's z axis (the 0.5 m edge) vertical, either way up, at the flat draft.
  const double alignment = std::abs(Basis(*action.body()).col(2).dot(world.up_W()));
  EXPECT_GT(alignment, std::cos(2 * kPi / 180));
  const double expected = size.z() * kBoxDensity / kWaterDensity;
  EXPECT_NEAR(Draft(box, *action.body(), world.water()), expected, 0.01 * expected);
}

INSTANTIATE_TEST_SUITE_P(Buoyancy, Floating,
                         ::testing::Values(FloatCase{1.0 / 60, GeometryWorld::Up::kZ},
                                           FloatCase{1.0 / 120, GeometryWorld::Up::kZ},
                                           FloatCase{1.0 / 240, GeometryWorld::Up::kZ},
                                           FloatCase{1.0 / 120, GeometryWorld::Up::kY}),
                         FloatCaseName);

// ---------------------------------------------------------------------------------------------
// Contacts with the committed assets: the DSRV (HACD compound, so its skirt is concave) against
// the seabed and the submarine (exact static triangle meshes).

std::string MeshPath(const std::string& name) {
  return std::string(AVALON_ASSETS_DIR) + "/meshes/" + name + ".off";
}

struct Dsrv {
  TriangleMesh mesh_B;  // recentred on the CG
  VehicleModel model;
  ConvexDecomposition pieces;
};

// The DSRV: hull mesh, a CG 0.1 m below the CB (the thesis's vehicle is bottom-heavy), inertia of
// a solid of its mass, `weight_ratio` = weight / buoyancy when submerged.
Dsrv LoadDsrv(double weight_ratio) {
  Dsrv dsrv;
  TriangleMesh mesh = LoadMesh({MeshPath("dsrv_hull")}).mesh;
  const SolidProperties solid = ComputeSolidProperties(mesh);
  const Vector3 cg = solid.centroid - Vector3(0, 0, 0.1);
  TranslateMesh(&mesh, -cg);
  dsrv.mesh_B = mesh;
  const double mass = weight_ratio * kWaterDensity * solid.volume;
  RigidMass body = solid.Solid(mass / solid.volume);
  body.center = Vector3(0, 0, 0);
  Damping damping;
  damping.linear << 2e3, 2e4, 2e4, 1e6, 2e6, 2e6;
  damping.quadratic << 1e3, 3e4, 3e4, 1e4, 1e5, 1e5;
  dsrv.model = ModelFromMesh(mesh, body, damping);
  ConvexDecompositionSettings settings;
  settings.cache_directory = std::filesystem::temp_directory_path() / "avalon_hacd_cache";
  dsrv.pieces = DecomposeConvex(mesh, settings);
  return dsrv;
}

TEST(Contact, DsrvDroppedOnTheSeabedRestsWithoutSinkingInOrJitter) {
  GeometryWorld world;
  // Seabed block top at about z = -40 (its relief is ±2.6 m), exact triangle mesh.
  const TriangleMesh seabed = LoadMesh({MeshPath("seabed")}).mesh;
  world.AddStatic(MakeTriangleMeshShape(seabed), Vector3(0, 0, -40));
  const Dsrv dsrv = LoadDsrv(1.05);
  auto& action = world.AddVehicle(dsrv.mesh_B, dsrv.model, MakeCompoundShape(dsrv.pieces),
                                  Matrix3::Identity(), Vector3(0, 0, -30));
  btRigidBody* body = action.body();
  const double dt = 1.0 / 240;
  for (double t = 0; t < 50; t += dt) {
    world.Step(dt);
  }
  // Resting: in contact with the seabed, ...
  const Vector3 rest = Origin(*body);
  EXPECT_LT(rest.z(), -30 - 3);
  double deepest_penetration = 0;
  int contacts = 0;
  const int manifolds = world.world().getDispatcher()->getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* manifold =
        world.world().getDispatcher()->getManifoldByIndexInternal(m);
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      deepest_penetration =
          std::min(deepest_penetration, double(manifold->getContactPoint(c).getDistance()));
      ++contacts;
    }
  }
  EXPECT_GT(contacts, 0);
  // ... not sunk in (Bullet's contact distance is negative when penetrating) ...
  EXPECT_GT(deepest_penetration, -0.02);
  // ... and still: over two more seconds it moves less than a millimetre and never faster than
  // 2 mm/s or 0.002 rad/s.
  double fastest = 0, fastest_turn = 0;
  for (double t = 0; t < 2; t += dt) {
    world.Step(dt);
    fastest = std::max(fastest, double(body->getLinearVelocity().length()));
    fastest_turn = std::max(fastest_turn, double(body->getAngularVelocity().length()));
  }
  EXPECT_LT((Origin(*body) - rest).norm(), 1e-3);
  EXPECT_LT(fastest, 2e-3);
  EXPECT_LT(fastest_turn, 2e-3);
}

class DsrvRam : public ::testing::TestWithParam<double> {};

TEST_P(DsrvRam, DsrvDrivenIntoTheSubmarineHullIsStopped) {
  // The submarine lies along world x at the origin; the DSRV, 15 m to port at the axis height,
  // heads for its side at 2 m/s under a thrust that keeps pushing (8 kN: its drag at 2 m/s,
  // 2e3·u + 1e3·u², so it would cruise at 2 m/s). Bullet's CCD is on for the DSRV
  // (swept sphere of 0.5 m, motion threshold 0.1 m), so even at a 1/60 s substep (3.3 cm per
  // step) it cannot pass through the hull's single-surface triangle mesh.
  GeometryWorld world;
  const TriangleMesh submarine = LoadMesh({MeshPath("submarine")}).mesh;
  world.AddStatic(MakeTriangleMeshShape(submarine), Vector3(0, 0, -60));
  // Where the hull's side is on the DSRV's path, from Bullet's own ray test on the static mesh
  // (before the DSRV is there to be hit).
  btCollisionWorld::ClosestRayResultCallback ray(btVector3(-20, 30, -60), btVector3(-20, 0, -60));
  world.world().rayTest(ray.m_rayFromWorld, ray.m_rayToWorld, ray);
  ASSERT_TRUE(ray.hasHit());
  const double hull_side = ray.m_hitPointWorld.y();
  EXPECT_NEAR(hull_side, 5.03, 0.05);  // features.toml: pressure hull 10.06 m across
  const Dsrv dsrv = LoadDsrv(1.0);
  const Matrix3 R_WB = Eigen::AngleAxisd(-kPi / 2, Vector3::UnitZ()).toRotationMatrix();
  auto& action = world.AddVehicle(dsrv.mesh_B, dsrv.model, MakeCompoundShape(dsrv.pieces), R_WB,
                                  Vector3(-20, 15, -60));
  action.AddEffector(std::make_unique<ConstantThrust>(8e3));
  btRigidBody* body = action.body();
  body->setCcdMotionThreshold(0.1);
  body->setCcdSweptSphereRadius(0.5);
  body->setLinearVelocity(btVector3(0, -2, 0));
  action.RefreshState();
  // The bow tip: the foremost vertex of the hull.
  const Vector3 nose_B =
      *std::max_element(dsrv.mesh_B.vertices.begin(), dsrv.mesh_B.vertices.end(),
                        [](const Vector3& a, const Vector3& b) { return a.x() < b.x(); });
  double closest = 1e300;
  const double dt = GetParam();
  for (double t = 0; t < 30; t += dt) {
    world.Step(dt);
    closest = std::min(closest, (Origin(*body) + Basis(*body) * nose_B).y());
  }
  // The bow tip may end a little inside the hull's surface: the compound's convex pieces are
  // HACD's hulls of at most 64 vertices, which cut corners of the bow (by up to ~0.1 m here); the
  // contacts themselves penetrate no more than Bullet's slop.
  EXPECT_GT(closest, hull_side - 0.1) << "the DSRV's nose went into the hull";
  EXPECT_GT(Origin(*body).y(), hull_side + 5.0);
  double deepest_penetration = 0;
  for (int m = 0; m < world.world().getDispatcher()->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold =
        world.world().getDispatcher()->getManifoldByIndexInternal(m);
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      deepest_penetration =
          std::min(deepest_penetration, double(manifold->getContactPoint(c).getDistance()));
    }
  }
  EXPECT_GT(deepest_penetration, -0.02);
  EXPECT_LT(std::abs(double(body->getLinearVelocity().y())), 0.05) << "not stopped";
}

INSTANTIATE_TEST_SUITE_P(Contact, DsrvRam, ::testing::Values(1.0 / 60, 1.0 / 240),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return "Substep" + std::to_string(int(std::lround(1 / info.param)));
                         });

}  // namespace
}  // namespace avalon
