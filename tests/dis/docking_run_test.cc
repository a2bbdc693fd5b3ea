// The Ghost of the DSRV during the docking run itself (issue "Networked virtual world": during a
// docking run the Ghost's position error stays under the threshold plus one update's worth of
// motion). The DSRV is the scenario runner's, flown by its autopilot from start to seal.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "avalon/dis/listener.h"
#include "avalon/dis/publisher.h"
#include "avalon/scenario/runner.h"
#include "avalon/scenario/scenario.h"

namespace avalon {
namespace {

TEST(DisDockingRun, GhostOfTheDsrvStaysWithinThresholdPlusOneFrame) {
  ScenarioRunner runner(
      LoadScenario(std::string(AVALON_ASSETS_DIR) + "/scenarios/aligned_approach.toml"));

  DisPublisherSettings pub;
  pub.origin = {36.6, -121.9, 0};
  pub.udp.mode = UdpMode::kUnicast;
  pub.udp.destination = "127.0.0.1";
  pub.udp.destination_port = 9;  // discard; the PDUs are handed to the listener directly
  DisPublisher publisher(pub);
  DisEntitySettings entity;
  // Tighter than the standard's 1 m: the DSRV is slow. 0.25 m, so that the Ghost error of the
  // approach (0.15-0.2 m in the two precisions) tests the bound; at 0.5 m only the sealed DSRV's
  // spurious 0.44 m/s state velocity (fixed: the seal's force is credited through M,
  // docs/integration.md) took the error past half of it.
  entity.player.position_threshold = 0.25;
  const int handle = publisher.AddEntity(entity);
  DisListenerSettings ls;
  ls.origin = pub.origin;
  DisListener listener = DisListener::WithoutSocket(ls);

  const double frame = 1.0 / 30.0;
  std::vector<std::uint8_t> in_flight;
  double worst_margin = -1e9, worst_error = 0;
  int updates = 0, frames_checked = 0;
  for (int k = 0; !runner.finished(); ++k) {
    const double now = k * frame;
    if (k > 0) runner.Advance(now);
    const VehicleState& s = runner.dsrv_state();
    if (!in_flight.empty()) {  // an update sent last frame arrives now: one frame of latency
      listener.Ingest(in_flight.data(), in_flight.size(), now);
      in_flight.clear();
    }
    listener.Refresh(now);
    if (const Ghost* ghost = listener.FindGhost(entity.id)) {
      const Vector3 ghost_ned = listener.frame().NedFromEcef(ghost->RawPose(now).location_E);
      const double error = (ghost_ned - s.position_ned).norm();
      // Threshold + one frame of motion (+1 mm for the PDU's float32 velocity).
      const double bound = entity.player.position_threshold + s.Speed() * frame + 1e-3;
      worst_margin = std::max(worst_margin, error - bound);
      worst_error = std::max(worst_error, error);
      ++frames_checked;
    }
    if (publisher.Publish(handle, s) != UpdateReason::kNone) {
      in_flight.assign(publisher.last_pdu(), publisher.last_pdu() + publisher.last_pdu_size());
      ++updates;
    }
  }
  std::printf(
      "DSRV Ghost over the docking run: %d updates, worst error %.3f m (bound margin %.3f m)\n",
      updates, worst_error, worst_margin);
  EXPECT_GT(frames_checked, 1000);
  EXPECT_GT(updates, 3);
  EXPECT_LE(worst_margin, 0.0) << "worst Ghost error " << worst_error << " m";
  EXPECT_GT(worst_error, 0.5 * entity.player.position_threshold) << "the bound is not slack";
  // On the meshes the skirt seals at 126 s and the hatches open 20 s later, before the end.
  EXPECT_GE(runner.mating().phase_time(MatingPhase::kSealed), 0) << "the run should seal";
}

}  // namespace
}  // namespace avalon
