// Vehicle files that describe their geometry (issue 12): the [geometry] table's mesh, its check
// against [hydrostatics] (1 %, naming file and line), the MeshHull it gives the action, and the
// DSRV floating at the surface at the draft its mesh gives (Archimedes).
#include "avalon/vehicle_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "avalon/actuators/ballast.h"
#include "avalon/actuators/trim.h"
#include "avalon/error.h"
#include "avalon/frames.h"
#include "avalon/geometry/mesh_hull.h"
#include "avalon/vehicle.h"
#include "avalon/water.h"

namespace avalon {
namespace {

const std::string kAssets = AVALON_ASSETS_DIR;

// A vehicle file around the DSRV's physics mesh (59.2016 m^3, centroid 0.114 m forward of its
// origin, docs/assets.md) with the given hydrostatics and geometry lines.
std::string VehicleText(const std::string& hydrostatics, const std::string& geometry) {
  return "[vehicle]\nname = \"meshed\"\n"
         "[mass]\nmass = 30000.0\ncenter_of_gravity = [0.0, 0.0, 0.2]\n"
         "inertia = [2.0e4, 4.0e5, 4.0e5]\n"
         "[hydrostatics]\n" +
         hydrostatics +
         "[geometry]\n"
         "mesh = \"" +
         kAssets + "/meshes/dsrv_hull.off\"\n" + geometry;
}

// The error ParseVehicle gives for the text (fails the test when there is none).
ConfigError ErrorOf(const std::string& text) {
  try {
    ParseVehicle(text, "meshed.toml");
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return ConfigError("", 0, "", "");
}

TEST(VehicleGeometry, TheDsrvFileLoadsItsMeshWhoseVolumeAndCentroidMatchItsHydrostatics) {
  const Vehicle dsrv = LoadVehicle(kAssets + "/vehicles/dsrv.toml");
  ASSERT_TRUE(dsrv.geometry.has_value());
  const VehicleGeometry& g = *dsrv.geometry;
  EXPECT_EQ(g.mesh.path.filename(), "dsrv_hull.off");
  // docs/assets.md: 59.20 m^3, centroid (0.114, 0, -0.008) FLU = (0.114, 0, 0.008) in S.
  EXPECT_NEAR(g.solid.volume, 59.20, 0.01);
  EXPECT_NEAR(g.solid.centroid.x(), 0.114, 1e-3);
  EXPECT_NEAR(g.solid.centroid.z(), 0.008, 1e-3);
  const double displaced = g.solid.volume - g.free_flooding_volume;
  EXPECT_NEAR(displaced, dsrv.model.hydrostatics.displaced_volume,
              0.01 * dsrv.model.hydrostatics.displaced_volume);
  // mesh_B is mesh_S from the centre of gravity (the DSRV's body axes are S's).
  ASSERT_EQ(g.mesh_B.vertices.size(), g.mesh_S.vertices.size());
  const Vector3 cg = dsrv.model.mass.center_of_gravity;
  EXPECT_LT((g.mesh_B.vertices[7] - (g.mesh_S.vertices[7] - cg)).norm(), 1e-12);
  // The skirt rim (features.toml: 1.8 m below the axis) is the mesh's lowest point.
  EXPECT_NEAR(g.mesh_S.BoundsMax().z(), 1.8, 1e-6);  // the file's 6 decimals
}

TEST(VehicleGeometry, AVolumeMoreThanOnePercentFromTheMeshNamesTheDisplacedVolumeLine) {
  // 59.2016 - 23.104 = 36.0976 m^3 from the mesh; 2 % more is declared.
  const std::string text =
      VehicleText("displaced_volume = 36.82\n", "free_flooding_volume = 23.104\n");
  const ConfigError e = ErrorOf(text);
  EXPECT_EQ(e.file(), "meshed.toml");
  EXPECT_EQ(e.line(), 8) << e.what();
  EXPECT_EQ(e.field(), "hydrostatics.displaced_volume") << e.what();
  EXPECT_NE(std::string(e.what()).find("1 %"), std::string::npos) << e.what();
  // 0.5 % is within the check.
  EXPECT_NO_THROW(ParseVehicle(VehicleText("displaced_volume = 36.28\n"
                                           "center_of_buoyancy = [0.114, 0.0, 0.008]\n",
                                           "free_flooding_volume = 23.104\n"),
                               "meshed.toml"));
}

TEST(VehicleGeometry, ACentreOfBuoyancyFarFromTheMeshCentroidNamesItsLine) {
  // 0.114 m is 0.76 % of the 15 m length (passes); 0.5 m aft of that is 4 %.
  const ConfigError e =
      ErrorOf(VehicleText("displaced_volume = 36.0976\ncenter_of_buoyancy = [-0.4, 0.0, 0.0]\n",
                          "free_flooding_volume = 23.104\n"));
  EXPECT_EQ(e.line(), 9) << e.what();
  EXPECT_EQ(e.field(), "hydrostatics.center_of_buoyancy") << e.what();
  // Without free_flooding_volume the whole 59.2 m^3 displaces: 64 % from 36.1.
  EXPECT_EQ(ErrorOf(VehicleText("displaced_volume = 36.0976\n", "")).field(),
            "hydrostatics.displaced_volume");
}

TEST(VehicleGeometry, BadGeometryFieldsNameTheirLine) {
  const std::string hydro = "displaced_volume = 36.0976\n";
  ConfigError e = ErrorOf(VehicleText(hydro, "free_flooding_volume = 60.0\n"));
  EXPECT_EQ(e.field(), "geometry.free_flooding_volume") << e.what();
  EXPECT_EQ(e.line(), 11) << e.what();
  e = ErrorOf(VehicleText(hydro, "free_flooding_volume = 23.104\nscale = -1.0\n"));
  EXPECT_EQ(e.field(), "geometry.scale") << e.what();
  e = ErrorOf(VehicleText(hydro, "free_flooding_volume = 23.104\naxes = \"FFU\"\n"));
  EXPECT_EQ(e.field(), "geometry.axes") << e.what();
  e = ErrorOf(VehicleText(hydro, "free_flooding_volume = 23.104\nshape = \"box\"\n"));
  EXPECT_EQ(e.field(), "geometry.shape") << e.what();
  e = ErrorOf(VehicleText(hydro,
                          "free_flooding_volume = 23.104\n[geometry.decomposition]\n"
                          "concavity = 0.0\n"));
  EXPECT_EQ(e.field(), "geometry.decomposition.concavity") << e.what();
  EXPECT_EQ(e.line(), 13) << e.what();
  // A mesh file that is not there is named.
  std::string missing = VehicleText(hydro, "");
  missing.replace(missing.find("dsrv_hull.off"), 13, "no_such.off");
  e = ErrorOf(missing);
  EXPECT_NE(std::string(e.what()).find("no_such.off"), std::string::npos) << e.what();
}

TEST(VehicleGeometry, AttachGivesAMeshHullWithGeometryAndTheSubmergedHullWithout) {
  btSphereShape shape(1);
  btRigidBody body(btRigidBody::btRigidBodyConstructionInfo(1, nullptr, &shape));
  const Water water({}, Vector3(0, 0, -9.80665));
  const AttachedVehicle meshed =
      AttachVehicle(LoadVehicle(kAssets + "/vehicles/dsrv.toml"), &body, water);
  EXPECT_NE(dynamic_cast<const MeshHull*>(&meshed.action().hull()), nullptr);
  btRigidBody plain_body(btRigidBody::btRigidBodyConstructionInfo(1, nullptr, &shape));
  const AttachedVehicle plain =
      AttachVehicle(LoadVehicle(kAssets + "/vehicles/remus100.toml"), &plain_body, water);
  EXPECT_EQ(dynamic_cast<const MeshHull*>(&plain.action().hull()), nullptr);
  EXPECT_FALSE(LoadVehicle(kAssets + "/vehicles/remus100.toml").geometry.has_value());
}

TEST(VehicleGeometry, TheCollisionShapeIsTheCachedHacdCompoundOfTheMeshInTheBodyFrame) {
  Vehicle dsrv = LoadVehicle(kAssets + "/vehicles/dsrv.toml");
  VehicleGeometry& g = *dsrv.geometry;
  g.decomposition.cache_directory = std::filesystem::temp_directory_path() / "avalon_vehicle_hacd";
  const OwnedShape shape = MakeVehicleCollisionShape(g);
  EXPECT_GT(shape.part_count(), 50);  // HACD keeps the skirt open with ~120 pieces
  EXPECT_TRUE(DecomposeConvex(g.mesh_B, g.decomposition).from_cache);
  // Its bounds are the mesh's in B (HACD's hulls lie on the mesh's vertices; margin 1 cm).
  btVector3 lo, hi;
  shape.shape()->getAabb(btTransform::getIdentity(), lo, hi);
  EXPECT_NEAR(double(hi.z()), g.mesh_B.BoundsMax().z(), 0.05);
  EXPECT_NEAR(double(lo.x()), g.mesh_B.BoundsMin().x(), 0.05);
}

// ---------------------------------------------------------------------------------------------
// Archimedes: at the surface with empty ballast, the DSRV floats at the draft its mesh gives.

// Volume of the closed mesh below the horizontal plane z = h (S: z down, so "below" is z > h in
// depth terms; here the plane's lower side is z_S > h), by the divergence theorem with the field
// F = (0, 0, z - h): div F = 1, F vanishes on the lid the plane cuts, so the volume is the sum over
// the surface part beyond the plane of (z - h) n_z dA. Each triangle is clipped to z > h and fanned
// into triangles whose integral is exact: (mean z - h) times the signed projected area. This is a
// different computation from MeshHull's tetrahedra fanned to a point on the plane.
double VolumeBeyond(const TriangleMesh& mesh, double h) {
  double volume = 0;
  auto add = [&](const Vector3& a, const Vector3& b, const Vector3& c) {
    const double n_z_area = 0.5 * (b - a).cross(c - a).z();  // n_z dA over the triangle
    volume += ((a.z() + b.z() + c.z()) / 3 - h) * n_z_area;
  };
  for (const auto& t : mesh.triangles) {
    Vector3 polygon[4];
    int count = 0;
    for (int i = 0; i < 3; ++i) {
      const Vector3& p = mesh.vertices[t[i]];
      const Vector3& q = mesh.vertices[t[(i + 1) % 3]];
      if (p.z() > h) polygon[count++] = p;
      if ((p.z() > h) != (q.z() > h)) {
        const double s = (h - p.z()) / (q.z() - p.z());
        polygon[count++] = p + s * (q - p);
      }
    }
    for (int i = 1; i + 1 < count; ++i) add(polygon[0], polygon[i], polygon[i + 1]);
  }
  return volume;
}

TEST(VehicleGeometry, TheDsrvFloatsAtTheSurfaceAtTheDraftItsMeshGives) {
  Vehicle dsrv = LoadVehicle(kAssets + "/vehicles/dsrv.toml");
  const VehicleGeometry g = *dsrv.geometry;
  const double rho = 1025.0;
  // The floating mass: the dry mass and the mercury (the ballast is emptied below).
  double mercury = 0;
  for (const auto& e : dsrv.effectors) {
    if (auto* trim = dynamic_cast<const TrimSystem*>(e.get())) mercury += trim->settings().mass;
  }
  ASSERT_GT(mercury, 0);
  const double mass = dsrv.model.mass.mass + mercury;
  // The action scales the mesh's submerged fraction to the declared displacement, so Archimedes
  // asks for the mesh volume fraction m / (rho ∇) below the water (vehicle_geometry.h).
  const double fraction = mass / (rho * dsrv.model.hydrostatics.displaced_volume);
  ASSERT_LT(fraction, 1.0);  // empty, it floats
  const double target = fraction * VolumeBeyond(g.mesh_S, -1e3);
  EXPECT_NEAR(VolumeBeyond(g.mesh_S, -1e3), g.solid.volume, 1e-9 * g.solid.volume);
  // Level, the draft d puts the plane at z_S = z_keel - d (z_keel the lowest point, the rim).
  const double keel = g.mesh_S.BoundsMax().z(), top = g.mesh_S.BoundsMin().z();
  double lo = 0, hi = keel - top;
  for (int i = 0; i < 100; ++i) {
    const double d = 0.5 * (lo + hi);
    (VolumeBeyond(g.mesh_S, keel - d) < target ? lo : hi) = d;
  }
  const double expected_draft = 0.5 * (lo + hi);

  // The simulation: z-up world, the surface at z = 0, the DSRV level with its keel at 90 % of
  // the expected draft, at rest, ballast empty and valve shut.
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher(&configuration);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &configuration);
  world.setGravity(btVector3(0, 0, btScalar(-9.80665)));
  WaterSettings water_settings;
  water_settings.density = rho;
  const Water water(water_settings, Vector3(0, 0, -9.80665));
  const Matrix3 R_WB = water.ned().R_WN();  // S level, heading north; B = S for the DSRV
  const Vector3 cg_S = dsrv.model.mass.center_of_gravity;
  const Vector3 p_WB(0, 0, -(0.9 * expected_draft) + (keel - cg_S.z()));
  btSphereShape shape(1);
  btDefaultMotionState motion(btTransform(ToBullet(R_WB), ToBullet(p_WB)));
  btRigidBody body(btRigidBody::btRigidBodyConstructionInfo(btScalar(mass), &motion, &shape));
  world.addRigidBody(&body);
  AttachedVehicle attached = AttachVehicle(std::move(dsrv), &body, water);
  attached.Get<BallastTank>("ballast").SetVolume(0);
  world.addAction(&attached.action());
  attached.action().RefreshState();

  // Settle 600 s (heave is damped by the quadratic cross-flow drag alone), then average the
  // draft of the last 60 s: the deepest point of the mesh below the surface.
  const double dt = 1.0 / 240;
  auto draft = [&] {
    const btTransform& X = body.getWorldTransform();
    double deepest = 0;
    for (const Vector3& v : g.mesh_B.vertices) {
      deepest = std::min(deepest, double(X(ToBullet(v)).z()));
    }
    return -deepest;
  };
  double sum = 0, low = 1e300, high = -1e300;
  int samples = 0;
  for (int i = 0; i < 600 * 240; ++i) {
    world.stepSimulation(btScalar(dt), 1, btScalar(dt));
    if (i >= 540 * 240) {
      const double d = draft();
      sum += d;
      low = std::min(low, d);
      high = std::max(high, d);
      ++samples;
    }
  }
  const double settled = sum / samples;
  // Archimedes within 1 % (the bound). Heave and pitch are damped only by quadratic
  // drag, so after 540 s they still ring by about a centimetre: the mean of the last 60 s is
  // compared, and the ringing must have died down to within ±1 % of the draft.
  EXPECT_NEAR(settled, expected_draft, 0.01 * expected_draft)
      << "expected " << expected_draft << " m, settled " << settled << " m";
  EXPECT_LT(high - low, 0.02 * expected_draft) << "still moving: " << low << " to " << high;
  std::printf("draft: expected %.4f m from the mesh, settled %.4f m (%.3f %%), ringing %.4f m\n",
              expected_draft, settled, 100 * (settled - expected_draft) / expected_draft,
              high - low);
  // The buoyancy carries the weight: the displaced volume is m / rho.
  EXPECT_NEAR(attached.action().state().submerged_volume, mass / rho, 0.01 * mass / rho);
  world.removeAction(&attached.action());
  world.removeRigidBody(&body);
}

}  // namespace
}  // namespace avalon
