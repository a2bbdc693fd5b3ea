#include "scenario/docking_world.h"

#include <algorithm>
#include <cmath>

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>

#include "avalon/error.h"
#include "avalon/geometry/triangle_mesh.h"

namespace avalon::internal {
namespace {

btTransform ToTransform(const Matrix3& R, const Vector3& p) {
  return btTransform(ToBullet(R), ToBullet(p));
}

// A mesh contact point within this of the rim face or a seat face (along its axis) lies on it:
// the collision margin and the solver's slop, with room [m].
constexpr double kFaceTolerance = 0.03;

// A mesh in the SNAME frame S (FRD) of its body, from the file's axes.
TriangleMesh LoadMeshS(const std::filesystem::path& path, const std::string& axes) {
  MeshImport import;
  import.path = path;
  import.axes = axes;
  import.body_axes = "FRD";
  return LoadMesh(import).mesh;
}

// A capsule around a convex hull: the segment along the longest side of its bounding box through
// the box's centre, spanning every point's projection, and the farthest point's distance from
// that line plus the margin. Every point lies within r of the segment.
DockingWorld::BoundingCapsule CapsuleOf(const btConvexHullShape& hull) {
  const btVector3* points = hull.getUnscaledPoints();
  const int n = hull.getNumPoints();
  Vector3 lo = ToEigen(points[0]), hi = lo;
  for (int i = 1; i < n; ++i) {
    lo = lo.cwiseMin(ToEigen(points[i]));
    hi = hi.cwiseMax(ToEigen(points[i]));
  }
  int k = 0;
  (hi - lo).maxCoeff(&k);
  const Vector3 c = 0.5 * (lo + hi);
  const Vector3 u = Vector3::Unit(k);
  double t0 = 1e300, t1 = -1e300, r = 0;
  for (int i = 0; i < n; ++i) {
    const Vector3 d = ToEigen(points[i]) - c;
    const double t = d.dot(u);
    t0 = std::min(t0, t);
    t1 = std::max(t1, t);
    r = std::max(r, (d - t * u).norm());
  }
  return {c + t0 * u, c + t1 * u, r + double(hull.getMargin())};
}

// Distance between segments p0–p1 and q0–q1 (Ericson, Real-Time Collision Detection, 5.1.9).
double SegmentDistance(const Vector3& p0, const Vector3& p1, const Vector3& q0, const Vector3& q1) {
  const Vector3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 1e-12 && e <= 1e-12) return r.norm();
  if (a <= 1e-12) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-12) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), den = a * e - b * b;
      s = den > 1e-12 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p0 + s * d1) - (q0 + t * d2)).norm();
}

}  // namespace

DockingWorld::DockingWorld(const Scenario& sc) {
  world = std::make_unique<btDiscreteDynamicsWorld>(&dispatcher, &broadphase, &solver,
                                                    &collision_configuration);
  world->setGravity(btVector3(0, 0, btScalar(-kGravity)));
  // Deterministic solver order (no randomisation), as for every run of the same scenario.
  world->getSolverInfo().m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
  world->getSolverInfo().m_numIterations = 20;
  // Warm starting in full (Box2D's choice): a sealed skirt carries ΔP·A ≈ 2 MN through ~25 rim
  // points, and Bullet's default factor 0.85 dropped 15 % of that impulse every substep for the
  // iterations to find again across 25 points; what they missed rocked the DSRV on the seat at
  // 1.8 mm/s (tests/scenario/mesh_world_test.cc, the 60 s sealed check; 0.35 mm/s in full).
  world->getSolverInfo().m_warmstartingFactor = 1;
  // Coulomb friction acts anywhere in the contact's tangent plane: two friction directions per
  // contact, not Bullet's default one (along the sliding velocity, or an arbitrary tangent when
  // at rest), which leaves the other tangent direction free within each solve. With one, the DSRV
  // resting on the 10 deg slope (friction 0.48 against tan 10 deg = 0.18) crept down it 6.6 mm
  // in 60 s at 30 iterations, 16.6 mm at 40, 0.2 mm at 20 (more iterations, more creep); with
  // two, 0.2 mm at 30 (tests/scenario/mesh_geometry_test.cc, SlopeRest).
  world->getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;

  // Seabed: a plane at the scenario's depth, or the seabed mesh with its origin there (ENU axes,
  // the world's: scenario.h).
  const SeabedMeshSpec& bed = sc.seabed_mesh;
  btCollisionShape* seabed = nullptr;
  Vector3 p_W_bed(0, 0, -sc.seabed_depth);
  if (bed.path.empty()) {
    seabed_shape =
        std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), btScalar(-sc.seabed_depth));
    seabed = seabed_shape.get();
    p_W_bed = Vector3::Zero();
  } else {
    MeshImport import;
    import.path = bed.path;
    const TriangleMesh terrain = LoadMesh(import).mesh;
    if (bed.shape == SeabedMeshSpec::Shape::kHeightfield) {
      Vector3 center = Vector3::Zero();
      seabed_mesh_shape =
          MakeHeightfieldShape(SampleHeightGrid(terrain, bed.spacing, bed.path.string()), &center);
      p_W_bed += center;
    } else {
      seabed_mesh_shape = MakeTriangleMeshShape(terrain);
    }
    seabed = seabed_mesh_shape.shape();
  }
  btRigidBody::btRigidBodyConstructionInfo seabed_info(0, nullptr, seabed);
  seabed_info.m_startWorldTransform = ToTransform(Matrix3::Identity(), p_W_bed);
  seabed_body = std::make_unique<btRigidBody>(seabed_info);
  seabed_body->setFriction(btScalar(sc.seabed_friction));
  sc_seabed_depth = sc.seabed_depth;
  world->addRigidBody(seabed_body.get());
}

DockingWorld::~DockingWorld() {
  if (dsrv_body) world->removeRigidBody(dsrv_body.get());
  if (sub_body) world->removeRigidBody(sub_body.get());
  if (mother_body) world->removeRigidBody(mother_body.get());
  world->removeRigidBody(seabed_body.get());
}

void DockingWorld::BuildMeshes(const Scenario& sc, const VehicleModel& model,
                               const VehicleGeometry* geometry) {
  meshes = sc.collision == CollisionModel::kMeshes;
  if (!meshes) return;
  // The DSRV's mesh, and the file and line that named it.
  const bool override_mesh = !sc.dsrv.mesh.empty();
  if (!override_mesh && !geometry) {
    throw ConfigError(sc.dsrv.vehicle_file.string(), 0, "geometry",
                      "collision = \"meshes\" needs the DSRV's mesh: a [geometry] table here or "
                      "[dsrv] mesh in " +
                          sc.source);
  }
  const std::string dsrv_file = override_mesh ? sc.source : geometry->source;
  const int dsrv_line = override_mesh ? sc.dsrv.mesh_line : geometry->line;
  const std::string dsrv_field = override_mesh ? "dsrv.mesh" : "geometry.mesh";
  const TriangleMesh dsrv_S =
      override_mesh ? LoadMeshS(sc.dsrv.mesh, sc.dsrv.mesh_axes) : geometry->mesh_S;
  // Penetration is always recovered by split impulses, which move the bodies apart without
  // giving them velocity: Baumgarte recovery (Bullet's default for penetrations shallower than
  // 4 cm) made a 1 m/s ram on the hull rebound at 0.34 m/s.
  world->getSolverInfo().m_splitImpulse = 1;
  world->getSolverInfo().m_splitImpulsePenetrationThreshold = 0;
  // 30 iterations: with 20, the double-precision build still rocked the sealed DSRV at 2.6 mm/s
  // (single precision 0.35 mm/s); with 30 both stay under the 1 mm/s of the 60 s sealed check.
  world->getSolverInfo().m_numIterations = 30;
  seats = sc.submarine.seats;
  std::vector<Vector3> seat_centers;
  for (const SeatSpec& seat : seats) seat_centers.push_back(seat.position);
  try {
    mesh_shapes = BuildDockingShapes(
        dsrv_S, model.R_BS, model.mass.center_of_gravity, sc.dsrv.rim_center, sc.dsrv.rim_axis,
        LoadMeshS(sc.submarine.mesh, sc.submarine.mesh_axes), seat_centers);
  } catch (const MissingMeshPart& e) {
    if (e.mesh() == MissingMeshPart::Mesh::kDsrv) {
      throw ConfigError(dsrv_file, dsrv_line, dsrv_field,
                        std::string(e.what()) + " (the scenario's dsrv.rim_center)");
    }
    throw ConfigError(sc.source, sc.submarine.mesh_line, "submarine.mesh",
                      std::string(e.what()) + " (its seats: " + sc.submarine.features.string() +
                          ", or [[submarine.seat]])");
  }
  // Contact points are classified against the seat faces the mesh has.
  for (size_t i = 0; i < seats.size(); ++i) seats[i].position = mesh_shapes.seat_faces_S[i];
}

std::optional<double> DockingWorld::SeabedDepthBelow(const Vector3& p_ned,
                                                     const NedFrame& ned) const {
  if (!seabed_mesh_shape.shape()) return sc_seabed_depth;
  // A ray straight down through the seabed's whole height range.
  const Vector3 top = ned.PositionWorld(Vector3(p_ned.x(), p_ned.y(), -1e4));
  const Vector3 bottom = ned.PositionWorld(Vector3(p_ned.x(), p_ned.y(), 1e5));
  btCollisionWorld::ClosestRayResultCallback hit(ToBullet(top), ToBullet(bottom));
  world->rayTest(ToBullet(top), ToBullet(bottom), hit);
  if (!hit.hasHit() || hit.m_collisionObject != seabed_body.get()) return std::nullopt;
  return ned.PositionNed(ToEigen(hit.m_hitPointWorld)).z();
}

SubmarineMotion DockingWorld::BuildSubmarine(const Scenario& sc, const NedFrame& ned) {
  // Submarine: capsule hull, sail box and seat discs, in its SNAME frame (the body frame).
  const SubmarineSpec& ss = sc.submarine;
  const double radius = 0.5 * ss.diameter;
  sub_shape = std::make_unique<btCompoundShape>(false);
  auto hull = std::make_unique<btCapsuleShapeX>(btScalar(radius), btScalar(ss.length - 2 * radius));
  sub_hull = hull.get();
  sub_shape->addChildShape(btTransform::getIdentity(), hull.get());
  shapes.push_back(std::move(hull));
  auto sail = std::make_unique<btBoxShape>(ToBullet(Vector3(0.5 * ss.sail_size.cwiseMax(0.02))));
  sub_sail = sail.get();
  sub_shape->addChildShape(ToTransform(Matrix3::Identity(), ss.sail_position), sail.get());
  shapes.push_back(std::move(sail));
  constexpr double kSeatThickness = 0.2;
  for (const SeatSpec& seat : ss.seats) {
    // A disc whose face (its −z side in S, "up") is at the seat position.
    auto disc = std::make_unique<btCylinderShapeZ>(
        btVector3(btScalar(seat.radius), btScalar(seat.radius), btScalar(0.5 * kSeatThickness)));
    const Vector3 c = seat.position + Vector3(0, 0, 0.5 * kSeatThickness);
    sub_shape->addChildShape(ToTransform(Matrix3::Identity(), c), disc.get());
    shapes.push_back(std::move(disc));
  }
  SubmarineMotion motion;
  motion.position_ned = ss.position_ned;
  motion.attitude = ss.attitude;
  motion.speed = ss.speed;
  motion.yaw_rate = ss.yaw_rate;
  if (ss.mode == SubmarineMode::kResting) {
    const std::optional<double> below = SeabedDepthBelow(ss.position_ned, ned);
    if (!below) {
      throw ConfigError(sc.source, sc.seabed_mesh.line, "seabed.mesh",
                        "the resting submarine's O is not above the seabed mesh");
    }
    const double bed_depth = *below;
    // On the bed: the lowest point of the listed, trimmed capsule touches the seabed.
    const Matrix3 R_NS = RotationFromEuler(ss.attitude);
    const Vector3 axis_ned = R_NS.col(0);
    const double half = 0.5 * ss.length - radius;
    motion.position_ned.z() = bed_depth - radius - half * std::abs(axis_ned.z());
    if (meshes) {
      // The hull's lowest point on the bed (mesh_world.h: appendages below it are dug in).
      double lowest = -1e300;
      for (const Vector3& v : mesh_shapes.submarine_hull_points) {
        lowest = std::max(lowest, (R_NS * v).z());
      }
      motion.position_ned.z() = bed_depth - lowest;
    }
    motion.speed = 0;
    motion.yaw_rate = 0;
  }
  return motion;
}

void DockingWorld::AddSubmarine(const Scenario& sc, const Matrix3& R_WS_sub,
                                const Vector3& p_W_sub) {
  const SubmarineSpec& ss = sc.submarine;
  btCollisionShape* shape =
      meshes ? mesh_shapes.submarine.get() : static_cast<btCollisionShape*>(sub_shape.get());
  btRigidBody::btRigidBodyConstructionInfo sub_info(0, nullptr, shape);
  sub_info.m_startWorldTransform = ToTransform(R_WS_sub, p_W_sub);
  sub_info.m_friction = btScalar(0.8);
  sub_body = std::make_unique<btRigidBody>(sub_info);
  if (ss.mode == SubmarineMode::kMoving) {
    sub_body->setCollisionFlags(sub_body->getCollisionFlags() |
                                btCollisionObject::CF_KINEMATIC_OBJECT);
    sub_body->setActivationState(DISABLE_DEACTIVATION);
  }
  world->addRigidBody(sub_body.get());
}

void DockingWorld::AddMother(const Matrix3& R_WS, const Vector3& p_W) {
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, mesh_shapes.submarine.get());
  info.m_startWorldTransform = ToTransform(R_WS, p_W);
  info.m_friction = btScalar(0.8);
  mother_body = std::make_unique<btRigidBody>(info);
  mother_body->setCollisionFlags(mother_body->getCollisionFlags() |
                                 btCollisionObject::CF_KINEMATIC_OBJECT);
  mother_body->setActivationState(DISABLE_DEACTIVATION);
  world->addRigidBody(mother_body.get());
}

btRigidBody* DockingWorld::AddDsrv(const Scenario& sc, const VehicleModel& model,
                                   const NedFrame& ned) {
  // DSRV: the vehicle file's model on a compound of a capsule and the rim spheres.
  const DsrvSpec& ds = sc.dsrv;
  R_BS = model.R_BS;
  p_BoO_B = model.p_BoO_B();
  auto to_B = [&](const Vector3& p_S) { return Vector3(p_BoO_B + R_BS * p_S); };
  dsrv_shape = std::make_unique<btCompoundShape>(false);
  const double r_hull = 0.5 * ds.hull_diameter;
  auto hull =
      std::make_unique<btCapsuleShapeX>(btScalar(r_hull), btScalar(ds.hull_length - 2 * r_hull));
  dsrv_hull = hull.get();
  // The capsule's axis is x in S; in B it is R_BS x.
  Matrix3 R_B_capsule = R_BS;
  dsrv_shape->addChildShape(ToTransform(R_B_capsule, to_B(ds.hull_center)), hull.get());
  shapes.push_back(std::move(hull));
  // Rim: spheres around the rim circle, their lowest points on the rim face.
  const Vector3 axis = ds.rim_axis;
  const Vector3 e1 = axis.unitOrthogonal();
  const Vector3 e2 = axis.cross(e1);
  const double rim_r = sc.mating.skirt.rim_radius;
  rim_count = ds.rim_spheres;
  for (int i = 0; i < ds.rim_spheres; ++i) {
    const double phi = 2.0 * M_PI * i / ds.rim_spheres;
    const Vector3 p_S = ds.rim_center + rim_r * (std::cos(phi) * e1 + std::sin(phi) * e2) -
                        ds.rim_sphere_radius * axis;
    auto sphere = std::make_unique<btSphereShape>(btScalar(ds.rim_sphere_radius));
    dsrv_shape->addChildShape(ToTransform(Matrix3::Identity(), to_B(p_S)), sphere.get());
    shapes.push_back(std::move(sphere));
  }
  const Matrix3 R_WN = ned.R_WN();
  const EulerAngles& a0 = ds.attitude;
  const Matrix3 R_WS = R_WN * RotationFromEuler(a0);
  const Matrix3 R_WB = R_WS * R_BS.transpose();
  const Vector3 p_WO = ned.PositionWorld(ds.position_ned);
  const Vector3 p_WB = p_WO - R_WB * p_BoO_B;
  dsrv_motion = std::make_unique<btDefaultMotionState>(ToTransform(R_WB, p_WB));
  btVector3 inertia(1, 1, 1);
  btCompoundShape* shape = meshes ? mesh_shapes.dsrv.get() : dsrv_shape.get();
  shape->calculateLocalInertia(btScalar(model.mass.mass), inertia);
  btRigidBody::btRigidBodyConstructionInfo dsrv_info(btScalar(model.mass.mass), dsrv_motion.get(),
                                                     shape, inertia);
  if (meshes) {
    auto* hull =
        static_cast<btConvexShape*>(mesh_shapes.dsrv->getChildShape(mesh_shapes.dsrv_hull_child));
    dsrv_capsule = CapsuleOf(*static_cast<btConvexHullShape*>(hull));
    for (btConvexShape* piece : mesh_shapes.submarine_clearance) {
      gjk.push_back(std::make_unique<btGjkPairDetector>(hull, piece, &simplex, nullptr));
      piece_capsules.push_back(CapsuleOf(*static_cast<btConvexHullShape*>(piece)));
    }
  }
  dsrv_info.m_friction = btScalar(ds.friction);
  dsrv_body = std::make_unique<btRigidBody>(dsrv_info);
  dsrv_body->setLinearVelocity(ToBullet(Vector3(R_WS * ds.velocity)));
  world->addRigidBody(dsrv_body.get());
  return dsrv_body.get();
}

DockingContacts DockingWorld::ReadContacts(int target_seat) {
  DockingContacts c;
  const int seat_child = seat_first + target_seat;
  btDispatcher* d = world->getDispatcher();
  for (int i = 0; i < d->getNumManifolds(); ++i) {
    const btPersistentManifold* pm = d->getManifoldByIndexInternal(i);
    const bool dsrv0 = pm->getBody0() == dsrv_body.get();
    const bool dsrv1 = pm->getBody1() == dsrv_body.get();
    if (!dsrv0 && !dsrv1) continue;
    const btCollisionObject* other = dsrv0 ? pm->getBody1() : pm->getBody0();
    const bool with_sub = other == sub_body.get();
    for (int j = 0; j < pm->getNumContacts(); ++j) {
      const btManifoldPoint& pt = pm->getContactPoint(j);
      if (pt.getDistance() > kContactDistance) continue;
      c.impulse += double(pt.getAppliedImpulse());
      if (!with_sub) continue;
      if (meshes) {
        // Where the points lie: on the rim face (DSRV S) and on a seat face (submarine S).
        const btVector3& a = dsrv0 ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB();
        const btVector3& b = dsrv0 ? pt.getPositionWorldOnB() : pt.getPositionWorldOnA();
        const Vector3 p_B = ToEigen(dsrv_body->getWorldTransform().invXform(a));
        const Vector3 p_S = R_BS.transpose() * (p_B - p_BoO_B);
        const RimGeometry& rim = mesh_shapes.rim;
        const Vector3 r = p_S - rim.center_S;
        const double axial = r.dot(rim.axis_S);
        const bool on_rim = std::abs(axial) <= kFaceTolerance &&
                            (r - axial * rim.axis_S).norm() <= rim.outer_radius + kFaceTolerance;
        const Vector3 q_S = ToEigen(sub_body->getWorldTransform().invXform(b));
        int seat_hit = -1;
        for (int k = 0; k < int(seats.size()); ++k) {
          const Vector3 e = q_S - seats[k].position;
          if (std::abs(e.z()) <= kFaceTolerance &&
              e.head<2>().norm() <= seats[k].radius + kFaceTolerance) {
            seat_hit = k;
          }
        }
        if (on_rim && seat_hit == target_seat) {
          ++c.rim_contacts;
          c.rim_impulse += double(pt.getAppliedImpulse());
        } else if (!on_rim && seat_hit < 0) {
          c.hull_contact = true;
          c.hull_distance = std::min(c.hull_distance, double(pt.getDistance()));
        }
        continue;
      }
      const int dsrv_child = dsrv0 ? pt.m_index0 : pt.m_index1;
      const int sub_child = dsrv0 ? pt.m_index1 : pt.m_index0;
      const bool rim = dsrv_child >= rim_first && dsrv_child < rim_first + rim_count;
      if (rim && sub_child == seat_child) {
        ++c.rim_contacts;
        c.rim_impulse += double(pt.getAppliedImpulse());
      }
      if (dsrv_child == 0 && sub_child < seat_first) {
        c.hull_contact = true;
        c.hull_distance = std::min(c.hull_distance, double(pt.getDistance()));
      }
    }
  }
  return c;
}

double DockingWorld::GjkClearance() {
  if (meshes) {
    btGjkPairDetector::ClosestPointInput input;
    input.m_transformA = dsrv_body->getWorldTransform();
    input.m_transformB = sub_body->getWorldTransform();
    double clearance = 1e300;
    // The DSRV's capsule in the submarine's frame S.
    const btTransform X_SB = input.m_transformB.inverse() * input.m_transformA;
    const Vector3 a = ToEigen(X_SB(ToBullet(dsrv_capsule.a)));
    const Vector3 b = ToEigen(X_SB(ToBullet(dsrv_capsule.b)));
    for (size_t i = 0; i < gjk.size(); ++i) {
      const BoundingCapsule& q = piece_capsules[i];
      const double bound = SegmentDistance(a, b, q.a, q.b) - dsrv_capsule.r - q.r;
      if (bound > kExactClearance) {
        clearance = std::min(clearance, bound);
        continue;
      }
      const std::unique_ptr<btGjkPairDetector>& detector = gjk[i];
      btPointCollector result;
      detector->getClosestPoints(input, result, nullptr);
      // No result: the pieces overlap within their margins (GJK without a penetration solver).
      clearance =
          std::min(clearance, result.m_hasResult ? std::max(0.0, double(result.m_distance)) : 0.0);
    }
    return clearance;
  }
  // Hull clearance: GJK between the DSRV's hull capsule and the submarine's hull and sail while
  // apart; once they touch, the deepest contact point (negative: penetration).
  const btTransform X_dsrv = dsrv_body->getWorldTransform() * dsrv_shape->getChildTransform(0);
  double clearance = 1e300;
  for (int child = 0; child < 2; ++child) {
    btConvexShape* shape = child == 0 ? sub_hull : sub_sail;
    btGjkPairDetector gjk(dsrv_hull, shape, &simplex, nullptr);
    btGjkPairDetector::ClosestPointInput input;
    input.m_transformA = X_dsrv;
    input.m_transformB = sub_body->getWorldTransform() * sub_shape->getChildTransform(child);
    btPointCollector result;
    gjk.getClosestPoints(input, result, nullptr);
    if (result.m_hasResult)
      clearance = std::min(clearance, std::max(0.0, double(result.m_distance)));
  }
  return clearance;
}

}  // namespace avalon::internal
