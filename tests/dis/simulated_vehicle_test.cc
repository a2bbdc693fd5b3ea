// The Player/Ghost loop on a vehicle simulated by the hydrodynamics action: a neutrally buoyant
// 5 m spheroid launched with surge, sway, heave and yaw. The Munk moment makes it yaw and pitch
// on its own, and the metacentric restoring moment makes it rock, so the track is a real
// manoeuvre rather than a formula.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include <gtest/gtest.h>

#include "avalon/dis/listener.h"
#include "avalon/dis/publisher.h"
#include "support/models.h"
#include "support/test_world.h"

namespace avalon {
namespace {

struct Outcome {
  int updates = 0;
  double worst_margin = -1e9;        // max over frames of (raw Ghost error − bound)
  double worst_shown_margin = -1e9;  // the same for the blended pose shown
  double worst_error = 0;
  double distance = 0;
};

Outcome RunCoasting(const testing::WorldFrame& world_frame, double frame_dt,
                    const PlayerSettings& ps) {
  testing::TestWorld world(world_frame);
  HydrodynamicsAction& action =
      world.AddVehicle(testing::SpheroidModel(5.0, 1.0, 0.05), {0, 0, 30});
  Vector6 nu;
  nu << 1.5, 0.3, 0.1, 0.0, 0.0, 0.04;
  world.SetBodyVelocity(action, nu);

  DisPublisherSettings pub;
  pub.origin = {36.6, -121.9, 0};
  pub.udp.mode = UdpMode::kUnicast;
  pub.udp.destination = "127.0.0.1";
  pub.udp.destination_port = 9;  // discard; the PDUs are handed to the listener directly
  DisPublisher publisher(pub);
  DisEntitySettings es;
  es.player = ps;
  const int handle = publisher.AddEntity(es);
  DisListenerSettings ls;
  ls.origin = pub.origin;
  DisListener listener = DisListener::WithoutSocket(ls);

  Outcome out;
  std::vector<std::uint8_t> in_flight;
  const Vector3 start = action.state().position_ned;
  double max_acceleration = 0;
  Vector3 last_v_N = Vector3::Zero();
  const int frames = int(std::lround(60.0 / frame_dt));
  for (int k = 0; k <= frames; ++k) {
    const double now = k * frame_dt;
    if (k > 0) world.Run(frame_dt, frame_dt / 4);
    const VehicleState& s = action.state();
    // An update sent last frame arrives now: one frame of latency.
    if (!in_flight.empty()) {
      listener.Ingest(in_flight.data(), in_flight.size(), now);
      in_flight.clear();
    }
    listener.Refresh(now);
    // The largest acceleration over ground so far, from successive velocities in NED.
    const Vector3 v_N = s.R_NS * s.nu.head<3>();
    if (k > 0) max_acceleration = std::max(max_acceleration, (v_N - last_v_N).norm() / frame_dt);
    last_v_N = v_N;
    if (const RemoteEntity* e = listener.Find(es.id)) {
      // Raw dead reckoning: threshold + one frame of motion, plus 1 mm for float32 velocities.
      const double bound = ps.position_threshold + s.Speed() * frame_dt + 1e-3;
      const Vector3 raw_N =
          listener.frame().NedFromEcef(listener.FindGhost(es.id)->RawPose(now).location_E);
      const double raw = (raw_N - s.position_ned).norm();
      // Shown pose: also the new track's own error growth while a correction fades in over the
      // blend time T, at most ½·a·T².
      const double blend = ls.ghost.blend_time;
      const double shown = (e->position_ned - s.position_ned).norm();
      out.worst_margin = std::max(out.worst_margin, raw - bound);
      out.worst_shown_margin = std::max(out.worst_shown_margin,
                                        shown - (bound + 0.5 * max_acceleration * blend * blend));
      out.worst_error = std::max(out.worst_error, raw);
    }
    if (publisher.Publish(handle, s) != UpdateReason::kNone) {
      in_flight.assign(publisher.last_pdu(), publisher.last_pdu() + publisher.last_pdu_size());
      ++out.updates;
    }
  }
  out.distance = (action.state().position_ned - start).norm();
  return out;
}

TEST(DisSimulatedVehicle, GhostFollowsASimulatedSpheroidWithinThresholdPlusOneFrame) {
  PlayerSettings position_only;  // so that the error has to approach the threshold
  position_only.orientation_threshold = 3.2;
  position_only.heartbeat = 1000;
  for (double frame_dt : {1.0 / 25, 1.0 / 50}) {
    for (const PlayerSettings& ps : {PlayerSettings(), position_only}) {
      const Outcome o = RunCoasting({}, frame_dt, ps);
      EXPECT_GT(o.distance, 30.0) << "the vehicle must actually travel";
      EXPECT_LE(o.worst_margin, 0.0) << "frame " << frame_dt;
      EXPECT_LE(o.worst_shown_margin, 0.0) << "frame " << frame_dt;
      EXPECT_GT(o.updates, 1);
    }
    EXPECT_GT(RunCoasting({}, frame_dt, position_only).worst_error, 0.5)
        << "the bound is not slack";
  }
}

TEST(DisSimulatedVehicle, UpdateCountDoesNotDependOnTheBulletWorldsAxes) {
  // Drake's habit: the same run in a z-up world and in a y-up world turned about the vertical.
  const int z_up = RunCoasting({}, 1.0 / 50, PlayerSettings()).updates;
  testing::WorldFrame y_up;
  y_up.up = testing::WorldFrame::Up::kY;
  y_up.yaw_about_vertical = 0.7;
  // Single-precision Bullet integrates slightly differently in each frame: allow 10 %.
  const double slack = std::is_same_v<btScalar, float> ? 0.1 : 0.02;
  EXPECT_NEAR(RunCoasting(y_up, 1.0 / 50, PlayerSettings()).updates, z_up,
              std::max(1.0, slack * z_up));
}

}  // namespace
}  // namespace avalon
