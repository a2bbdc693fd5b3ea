// DockingWorld: the Bullet world of a docking scenario — its bodies and their collision shapes
// (the seabed, the submarine, the DSRV), what touches what after a substep (the rim on the target
// seat, the hull on the submarine, any DSRV contact) and the hull clearance. ScenarioRunner owns
// one; the physics that acts on the bodies (hydrodynamics, mating) is added to its world as
// actions by the runner.
//
// World frame W: z up, gravity (0, 0, −g); the submarine's and the DSRV's body frames are as
// runner.h states. Shapes are the meshes (collision = "meshes", mesh_world.h: the DSRV's hull,
// skirt sectors and shroud, the submarine's convex shells; contacts classified by where their
// points lie) or primitives (the submarine a capsule hull, a sail box and one disc per seat; the
// DSRV a capsule hull and a ring of rim spheres; contacts by child index).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <btBulletDynamicsCommon.h>

#include "avalon/docking/submarine_model.h"
#include "avalon/frames.h"
#include "avalon/geometry/collision_shapes.h"
#include "avalon/scenario/mesh_world.h"
#include "avalon/scenario/scenario.h"
#include "avalon/types.h"
#include "avalon/vehicle_geometry.h"
#include "avalon/vehicle_model.h"

namespace avalon::internal {

/// What the DSRV touched in one substep (manifold points closer than kContactDistance).
struct DockingContacts {
  int rim_contacts = 0;          ///< rim points on the target seat
  double rim_impulse = 0;        ///< their applied impulse [N·s]
  double hull_distance = 1e300;  ///< deepest DSRV hull – submarine hull/sail point [m]
  bool hull_contact = false;     ///< the DSRV hull touched the submarine's hull or sail
  double impulse = 0;            ///< every DSRV contact, with anything [N·s]
};

/// Standard gravity [m/s²]: the world's gravity is (0, 0, −kGravity), and the water's.
constexpr double kGravity = 9.80665;
/// A manifold point closer than this is a contact [m].
constexpr double kContactDistance = 0.01;
/// On the meshes the clearance is exact (GJK) below this [m], a lower bound above it.
constexpr double kExactClearance = 0.25;

struct DockingWorld {
  /// The dynamics world with deterministic solver settings, gravity (0, 0, −g) and the seabed:
  /// the plane at the scenario's depth, or its seabed mesh (a heightfield or BVH, scenario.h).
  /// Throws ConfigError for a bad seabed mesh.
  explicit DockingWorld(const Scenario& sc);
  ~DockingWorld();
  DockingWorld(const DockingWorld&) = delete;
  DockingWorld& operator=(const DockingWorld&) = delete;

  /// For collision = "meshes": loads both meshes and builds their shapes (before BuildSubmarine
  /// and AddDsrv, which then use them). The DSRV's mesh is the scenario's `[dsrv] mesh` when
  /// given, else the vehicle's [geometry] mesh (`geometry`, null when the file has none). Throws
  /// ConfigError for a bad mesh file, a DSRV without a mesh, or a mesh lacking the skirt or a
  /// seat (naming the file and line that named the mesh).
  void BuildMeshes(const Scenario& sc, const VehicleModel& model, const VehicleGeometry* geometry);
  /// Builds the submarine's shape and returns where it starts: a resting boat is lowered until
  /// its lowest point (on the meshes: its hull shell's) touches the seabed (on a seabed mesh, the
  /// bed straight below its O). Throws ConfigError if a seabed mesh is not below it.
  SubmarineMotion BuildSubmarine(const Scenario& sc, const NedFrame& ned);
  /// Depth of the seabed straight below the NED point's north and east [m]: the plane's depth,
  /// or where a ray straight down meets the seabed mesh (nullopt where it misses).
  std::optional<double> SeabedDepthBelow(const Vector3& p_ned, const NedFrame& ned) const;
  /// Adds the submarine's body at X_WS (static when resting, kinematic when moving).
  void AddSubmarine(const Scenario& sc, const Matrix3& R_WS, const Vector3& p_W);
  /// Adds the mission's mother submarine as a kinematic body at X_WS, on the submarine's mesh
  /// shape (the meshes only).
  void AddMother(const Matrix3& R_WS, const Vector3& p_W);
  /// Builds the DSRV's shape and adds its body for the vehicle's model, at the scenario's start
  /// pose and velocity. Returns the body.
  btRigidBody* AddDsrv(const Scenario& sc, const VehicleModel& model, const NedFrame& ned);

  /// The contacts of the last substep, for the seat `target_seat` (index in the scenario's seats).
  DockingContacts ReadContacts(int target_seat);
  /// Hull–submarine distance while apart, 0 once touching [m] (GJK between the DSRV's hull and
  /// the submarine's hull and sail; on the meshes, every submarine piece but the seats). On the
  /// meshes GJK runs only for a piece whose bounding capsules come within kExactClearance of the
  /// DSRV's; farther, the capsules' distance stands in (a lower bound, close for these
  /// cylindrical hulls): GJK on finely tessellated hulls costs ~120 µs a substep.
  double GjkClearance();

  btDefaultCollisionConfiguration collision_configuration;
  btCollisionDispatcher dispatcher{&collision_configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::unique_ptr<btCompoundShape> dsrv_shape;
  std::unique_ptr<btCompoundShape> sub_shape;
  std::unique_ptr<btStaticPlaneShape> seabed_shape;  ///< the flat bed (no seabed mesh)
  OwnedShape seabed_mesh_shape;                      ///< the seabed mesh's heightfield or BVH
  std::unique_ptr<btDefaultMotionState> dsrv_motion;
  std::unique_ptr<btRigidBody> dsrv_body;
  std::unique_ptr<btRigidBody> sub_body;     ///< the target submarine: mating, clearance
  std::unique_ptr<btRigidBody> mother_body;  ///< the other one, when there are two
  std::unique_ptr<btRigidBody> seabed_body;
  double sc_seabed_depth = 0;  ///< the scenario's seabed depth [m]

  // Child indices: DSRV hull 0, rim spheres [1, 1 + n); submarine hull 0, sail 1, seats [2, ...).
  int rim_first = 1;
  int rim_count = 0;
  int seat_first = 2;
  btConvexShape* dsrv_hull = nullptr;
  btConvexShape* sub_hull = nullptr;
  btConvexShape* sub_sail = nullptr;
  btVoronoiSimplexSolver simplex;
  // The mesh world: its shapes, the seats whose faces classify contact points, and one GJK
  // detector per submarine piece kept from substep to substep (its cached axis keeps the next
  // query short).
  bool meshes = false;
  DockingShapes mesh_shapes;
  std::vector<SeatSpec> seats;
  std::vector<std::unique_ptr<btGjkPairDetector>> gjk;
  /// A capsule around a convex piece in its body's frame: the segment a–b, radius r [m].
  struct BoundingCapsule {
    Vector3 a = Vector3::Zero(), b = Vector3::Zero();
    double r = 0;
  };
  BoundingCapsule dsrv_capsule;                 // DSRV B frame
  std::vector<BoundingCapsule> piece_capsules;  // submarine S frame, one per gjk detector
  Matrix3 R_BS = Matrix3::Identity();           ///< the DSRV's SNAME frame S in its body frame B
  Vector3 p_BoO_B = Vector3::Zero();            ///< from the DSRV's body origin to O [m], B
};

}  // namespace avalon::internal
