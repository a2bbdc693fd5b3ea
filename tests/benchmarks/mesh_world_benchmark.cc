// Issue 12's design choices for the docking world on the meshes, measured one by one: the DSRV
// resting on the aft seat of the resting submarine, one 240 Hz Bullet substep (collision and
// solver only, no hydrodynamics). Run from a Release build. The starting point is the
// naive world, the DSRV's HACD compound (~120 pieces) on the submarine's BVH triangle mesh.
//
// Counters: `contacts` manifold points touching, `pieces` convex pieces of the DSRV.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "avalon/frames.h"
#include "avalon/geometry/collision_shapes.h"
#include "avalon/geometry/triangle_mesh.h"
#include "avalon/scenario/mesh_world.h"

namespace {

using avalon::Matrix3;
using avalon::Vector3;

avalon::TriangleMesh LoadS(const char* name) {
  avalon::MeshImport import;
  import.path = std::string(AVALON_ASSETS_DIR) + "/meshes/" + name;
  import.axes = "FLU";
  import.body_axes = "FRD";  // SNAME S from the mesh's FLU
  return avalon::LoadMesh(import).mesh;
}

const Vector3 kCg(0, 0, 0.2);           // DSRV centre of gravity, S (dsrv.toml: BG 0.2 m)
const Vector3 kRim(0, 0, 1.8);          // rim face centre, S (features.toml)
const Vector3 kAftSeat(-10, 0, -5.18);  // seat face centre, submarine S (features.toml)
const Vector3 kForwardSeat(38.5, 0, -5.18);

// A world with the submarine static at the origin and the DSRV 5 mm above the aft seat, settled
// for 2 s under a small weight so the contacts are established.
struct SeatWorld {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  std::unique_ptr<btRigidBody> sub, dsrv;

  SeatWorld(btCollisionShape* dsrv_shape, btCollisionShape* sub_shape) {
    world.setGravity(btVector3(0, 0, -0.3));
    world.getSolverInfo().m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
    world.getSolverInfo().m_numIterations = 20;
    // S (FRD) in W (z up, north +y, east +x) at heading 0.
    Matrix3 R_WS;
    R_WS << 0, 1, 0, 1, 0, 0, 0, 0, -1;
    btRigidBody::btRigidBodyConstructionInfo si(0, nullptr, sub_shape);
    si.m_startWorldTransform = btTransform(avalon::ToBullet(R_WS), btVector3(0, 0, 0));
    sub = std::make_unique<btRigidBody>(si);
    world.addRigidBody(sub.get());
    const double mass = 37000;
    btVector3 inertia;
    dsrv_shape->calculateLocalInertia(btScalar(mass), inertia);
    btRigidBody::btRigidBodyConstructionInfo di(btScalar(mass), nullptr, dsrv_shape, inertia);
    const Vector3 p_S = kAftSeat - kRim + kCg + Vector3(0, 0, -0.005);
    di.m_startWorldTransform =
        btTransform(avalon::ToBullet(R_WS), avalon::ToBullet(Vector3(R_WS * p_S)));
    dsrv = std::make_unique<btRigidBody>(di);
    dsrv->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(dsrv.get());
    for (int i = 0; i < 480; ++i) Step();
  }
  ~SeatWorld() {
    world.removeRigidBody(dsrv.get());
    world.removeRigidBody(sub.get());
  }
  void Step() { world.stepSimulation(btScalar(1.0 / 240), 0, btScalar(1.0 / 240)); }
  int Contacts() {
    int n = 0;
    for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
      const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
      for (int j = 0; j < m->getNumContacts(); ++j) n += m->getContactPoint(j).getDistance() < 0.01;
    }
    return n;
  }
};

void Run(benchmark::State& state, btCollisionShape* dsrv, btCollisionShape* sub, int pieces) {
  SeatWorld w(dsrv, sub);
  for (auto _ : state) w.Step();
  state.counters["contacts"] = w.Contacts();
  state.counters["pieces"] = pieces;
  const double rest = avalon::ToEigen(w.dsrv->getLinearVelocity()).norm();
  state.counters["speed_mm_s"] = 1e3 * rest;
}

avalon::DockingShapes Shapes(const avalon::MeshWorldSettings& settings) {
  return avalon::BuildDockingShapes(LoadS("dsrv_hull.off"), Matrix3::Identity(), kCg, kRim,
                                    Vector3(0, 0, 1), LoadS("submarine.off"),
                                    {kAftSeat, kForwardSeat}, settings);
}

// The naive world: HACD compound (cached under the build tree) on the BVH.
void BM_NaiveHacdOnBvh(benchmark::State& state) {
  avalon::TriangleMesh dsrv = LoadS("dsrv_hull.off");
  avalon::TranslateMesh(&dsrv, -kCg);
  avalon::ConvexDecompositionSettings hacd;
  hacd.cache_directory = std::filesystem::current_path() / "hacd-cache";
  const avalon::OwnedShape compound =
      avalon::MakeCompoundShape(avalon::DecomposeConvex(dsrv, hacd));
  const avalon::OwnedShape bvh = avalon::MakeTriangleMeshShape(LoadS("submarine.off"));
  Run(state, compound.shape(), bvh.shape(), compound.part_count());
}
BENCHMARK(BM_NaiveHacdOnBvh)->Unit(benchmark::kMicrosecond);

// Parts (hull, skirt sectors, shroud) on the BVH: arg = skirt sectors.
void BM_PartsOnBvh(benchmark::State& state) {
  avalon::MeshWorldSettings s;
  s.skirt_sectors = int(state.range(0));
  s.submarine_bvh = true;
  avalon::DockingShapes shapes = Shapes(s);
  Run(state, shapes.dsrv.get(), shapes.submarine.get(), shapes.dsrv->getNumChildShapes());
}
BENCHMARK(BM_PartsOnBvh)->Arg(8)->Arg(24)->Unit(benchmark::kMicrosecond);

// Parts on the submarine's convex shells: arg = skirt sectors.
void BM_PartsOnShells(benchmark::State& state) {
  avalon::MeshWorldSettings s;
  s.skirt_sectors = int(state.range(0));
  avalon::DockingShapes shapes = Shapes(s);
  Run(state, shapes.dsrv.get(), shapes.submarine.get(), shapes.dsrv->getNumChildShapes());
}
BENCHMARK(BM_PartsOnShells)->Arg(4)->Arg(8)->Arg(12)->Arg(24)->Unit(benchmark::kMicrosecond);

// The same with Bullet's polyhedral contact clipping on every piece.
void BM_PartsOnShellsPolyhedral(benchmark::State& state) {
  avalon::MeshWorldSettings s;
  s.skirt_sectors = int(state.range(0));
  s.polyhedral = true;
  avalon::DockingShapes shapes = Shapes(s);
  Run(state, shapes.dsrv.get(), shapes.submarine.get(), shapes.dsrv->getNumChildShapes());
}
BENCHMARK(BM_PartsOnShellsPolyhedral)->Arg(8)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
