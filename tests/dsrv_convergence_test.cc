// How fine a substep a DSRV manoeuvre needs: the issue asks the docs to state the substep rate
// that keeps a DSRV manoeuvre within 1 %, against a fine-step reference (docs/integration.md).
#include <cmath>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include "avalon/frames.h"
#include "avalon/vehicle.h"
#include "support/test_world.h"

namespace avalon {
namespace {

struct Track {
  Vector3 position_ned;
  double distance = 0;
};

// 60 s of a turning dive from rest: propulsor at cruise, rudder and stern plane at half their
// limits.
Track RunTurningDive(double substep) {
  testing::TestWorld world;
  Vehicle dsrv = LoadVehicle(std::string(AVALON_ASSETS_DIR) + "/vehicles/dsrv.toml");
  const Matrix3 R_WB = world.water().ned().R_WN() * dsrv.model.R_BS.transpose();
  const Vector3 p_WB =
      world.water().ned().PositionWorld(Vector3(0, 0, 100)) - R_WB * dsrv.model.p_BoO_B();
  btSphereShape shape(1.2);
  btTransform X_WB(ToBullet(R_WB), ToBullet(p_WB));
  btDefaultMotionState motion(X_WB);
  btRigidBody body(btRigidBody::btRigidBodyConstructionInfo(1, &motion, &shape));
  world.world().addRigidBody(&body);
  AttachedVehicle vehicle = AttachVehicle(std::move(dsrv), &body, world.water());
  world.world().addAction(&vehicle.action());
  vehicle.SetPropulsionRpm(vehicle.roles().cruise_rpm);
  vehicle.SetRudder(0.5 * vehicle.rudder_limit());
  vehicle.SetSternPlane(0.25 * vehicle.stern_plane_limit());
  Track track;
  Vector3 last = vehicle.action().state().position_ned;
  const long steps = std::lround(60.0 / substep);
  for (long i = 0; i < steps; ++i) {
    world.world().stepSimulation(btScalar(substep), 1, btScalar(substep));
    const Vector3 p = vehicle.action().state().position_ned;
    track.distance += (p - last).norm();
    last = p;
  }
  track.position_ned = last;
  world.world().removeAction(&vehicle.action());
  world.world().removeRigidBody(&body);
  return track;
}

TEST(DsrvManoeuvre, SixtyHertzSubstepsStayWithinOnePercent) {
  const Track reference = RunTurningDive(1.0 / 1920.0);
  ASSERT_GT(reference.distance, 20.0) << "the DSRV should have covered ground";
  double error_60 = 1;
  for (int hz : {30, 60, 120, 240}) {
    const Track t = RunTurningDive(1.0 / hz);
    const double relative = (t.position_ned - reference.position_ned).norm() / reference.distance;
    std::printf("DSRV turning dive, %d Hz substeps: end-point error %.3f %% of %.1f m travelled\n",
                hz, 100 * relative, reference.distance);
    if (hz == 60) error_60 = relative;
  }
  EXPECT_LT(error_60, 0.01);
}

}  // namespace
}  // namespace avalon
