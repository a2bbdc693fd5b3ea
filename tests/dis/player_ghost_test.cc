#include "avalon/dis/player_ghost.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "avalon/dis/geodesy.h"
#include "avalon/error.h"

namespace avalon {
namespace {

constexpr double kPi = 3.14159265358979323846;
using A = DeadReckoningAlgorithm;

// What a receiver decodes from what the Player sends: the state after the wire's float rounding.
DeadReckoningState OverTheWire(const DeadReckoningState& s) {
  EntityStatePdu pdu;
  WriteDeadReckoningState(s, &pdu);
  return DeadReckoningStateFromPdu(pdu);
}

EntityMotion AtRest(const Vector3& location_E) {
  EntityMotion m;
  m.location_E = location_E;
  return m;
}

// Runs a Player on a vehicle at rest for `duration` and returns the times it sent.
std::vector<double> SendTimesAtRest(const PlayerSettings& settings, double duration, double dt) {
  Player player(settings);
  std::vector<double> sent;
  const int steps = int(std::lround(duration / dt));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    const EntityMotion m = AtRest({6378137.0, 0, 0});
    if (player.Check(t, m) != UpdateReason::kNone) {
      player.Sent(t, OverTheWire(MakeDeadReckoningState(settings.algorithm, m)));
      sent.push_back(t);
    }
  }
  return sent;
}

TEST(Player, DefaultsAreTheStandardsThresholds) {
  const PlayerSettings s;
  EXPECT_DOUBLE_EQ(s.position_threshold, 1.0);               // DRA_POS_THRSH
  EXPECT_DOUBLE_EQ(s.orientation_threshold, 3 * kPi / 180);  // DRA_ORIENT_THRSH
  EXPECT_DOUBLE_EQ(s.heartbeat, 5.0);                        // HRT_BEAT_TIMER
  EXPECT_DOUBLE_EQ(PlayerSettings::Thesis(15.0).position_threshold, 1.5);
}

TEST(Player, AtRestSendsOnlyTheFirstUpdateAndTheHeartbeat) {
  // dt is a power of two so that the frame times are exact.
  for (double heartbeat : {2.0, 5.0, 7.5}) {
    PlayerSettings s;
    s.heartbeat = heartbeat;
    const std::vector<double> sent = SendTimesAtRest(s, 30.0, 0.125);
    ASSERT_FALSE(sent.empty());
    EXPECT_EQ(sent.front(), 0.0);
    for (std::size_t i = 1; i < sent.size(); ++i) {
      EXPECT_DOUBLE_EQ(sent[i] - sent[i - 1], heartbeat) << "heartbeat " << heartbeat;
    }
    EXPECT_EQ(sent.size(), std::size_t(30.0 / heartbeat) + 1);
  }
}

TEST(Player, RejectsNonPositiveSettingsNamingTheField) {
  PlayerSettings s;
  s.heartbeat = 0;
  try {
    Player p(s);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "heartbeat");
  }
  s = PlayerSettings();
  s.position_threshold = std::nan("");
  EXPECT_THROW(Player{s}, ConfigError);
  s = PlayerSettings();
  s.orientation_threshold = -1;
  EXPECT_THROW(Player{s}, ConfigError);
  s = PlayerSettings();
  s.algorithm = A(12);
  EXPECT_THROW(Player{s}, ConfigError);
}

TEST(Player, SendsWhenTheOrientationErrorPassesItsThreshold) {
  // Rolling at 0.1 rad/s with a fixed-orientation algorithm: the Ghost's orientation is wrong by
  // 0.1·Δt, so updates come every 3° / 0.1 rad/s ≈ 0.52 s.
  PlayerSettings s;
  s.algorithm = A::kFpw;
  Player player(s);
  const double dt = 0.01, rate = 0.1;
  std::vector<double> sent;
  for (int k = 0; k <= 1000; ++k) {
    const double t = k * dt;
    EntityMotion m = AtRest({6378137.0, 0, 0});
    m.R_ES = Eigen::AngleAxisd(rate * t, Vector3::UnitX()).toRotationMatrix();
    m.angular_velocity_S = {rate, 0, 0};
    const UpdateReason reason = player.Check(t, m);
    if (reason != UpdateReason::kNone) {
      if (k > 0) {
        EXPECT_EQ(reason, UpdateReason::kOrientation);
      }
      player.Sent(t, OverTheWire(MakeDeadReckoningState(s.algorithm, m)));
      sent.push_back(t);
    }
  }
  ASSERT_GT(sent.size(), 3u);
  for (std::size_t i = 1; i < sent.size(); ++i) {
    EXPECT_NEAR(sent[i] - sent[i - 1], s.orientation_threshold / rate, dt + 1e-9);
  }
  // With the rotating algorithm the Ghost turns too: only heartbeats.
  PlayerSettings r = s;
  r.algorithm = A::kRpw;
  Player rotating(r);
  int updates = 0;
  for (int k = 0; k <= 1000; ++k) {
    const double t = k * dt;
    EntityMotion m = AtRest({6378137.0, 0, 0});
    m.R_ES = Eigen::AngleAxisd(rate * t, Vector3::UnitX()).toRotationMatrix();
    m.angular_velocity_S = {rate, 0, 0};
    if (rotating.Check(t, m) != UpdateReason::kNone) {
      rotating.Sent(t, OverTheWire(MakeDeadReckoningState(r.algorithm, m)));
      ++updates;
    }
  }
  EXPECT_EQ(updates, 3);  // t = 0, 5, 10
}

TEST(Player, ForceUpdateSendsAtTheNextCheck) {
  Player player{PlayerSettings()};
  const EntityMotion m = AtRest({6378137.0, 0, 0});
  ASSERT_EQ(player.Check(0, m), UpdateReason::kFirst);
  player.Sent(0, OverTheWire(MakeDeadReckoningState(A::kRvw, m)));
  EXPECT_EQ(player.Check(1, m), UpdateReason::kNone);
  player.ForceUpdate();
  EXPECT_EQ(player.Check(1.5, m), UpdateReason::kForced);
}

TEST(Ghost, TimesOutExactlyAsConfigured) {
  for (double timeout : {3.0, 7.0, 12.0, 132.0}) {
    GhostSettings s;
    s.timeout = timeout;
    Ghost ghost(s);
    EXPECT_TRUE(ghost.TimedOut(0)) << "a Ghost that never heard from its Player";
    DeadReckoningState state;
    ghost.Correct(10.0, state);
    EXPECT_FALSE(ghost.TimedOut(10.0 + 0.99 * timeout));
    EXPECT_FALSE(ghost.TimedOut(10.0 + timeout));
    EXPECT_TRUE(ghost.TimedOut(10.0 + 1.01 * timeout));
    ghost.Correct(10.0 + timeout, state);
    EXPECT_FALSE(ghost.TimedOut(10.0 + 1.5 * timeout)) << "an update restarts the timer";
  }
  GhostSettings bad;
  bad.timeout = 0;
  EXPECT_THROW(Ghost{bad}, ConfigError);
  bad = GhostSettings();
  bad.blend_time = -1;
  EXPECT_THROW(Ghost{bad}, ConfigError);
}

TEST(Ghost, BlendsACorrectionWithoutAJump) {
  GhostSettings s;
  s.blend_time = 1.0;
  Ghost ghost(s);
  DeadReckoningState first;
  first.algorithm = A::kFpw;
  first.linear_velocity = {1, 0, 0};
  ghost.Correct(0, first);
  // The true track turned: the update says the entity is at (2, 1, 0) going north-east.
  DeadReckoningState second = first;
  second.location_E = {2, 1, 0};
  second.linear_velocity = {0, 1, 0};
  second.R_ES = Eigen::AngleAxisd(0.5, Vector3::UnitZ()).toRotationMatrix();
  const DeadReckonedPose before = ghost.Pose(2.0);
  ghost.Correct(2.0, second);
  const DeadReckonedPose after = ghost.Pose(2.0);
  EXPECT_LT((after.location_E - before.location_E).norm(), 1e-12) << "no jump in position";
  EXPECT_LT((after.R_ES - before.R_ES).norm(), 1e-12) << "no jump in orientation";
  // Continuous on the way: small steps give small moves (speed 1 m/s plus the blend).
  Vector3 previous = after.location_E;
  for (int k = 1; k <= 200; ++k) {
    const Vector3 p = ghost.Pose(2.0 + k * 0.01).location_E;
    EXPECT_LT((p - previous).norm(), 0.01 * (1 + 2.0)) << k;
    previous = p;
  }
  // After the blend the Ghost shows pure dead reckoning of the new update.
  EXPECT_LT((ghost.Pose(3.5).location_E - ghost.RawPose(3.5).location_E).norm(), 1e-12);
  EXPECT_LT((ghost.Pose(3.5).R_ES - ghost.RawPose(3.5).R_ES).norm(), 1e-12);
}

TEST(Ghost, PositionCorrectionIsTheDisplayedPosesDistanceFromItsDeadReckoning) {
  GhostSettings s;
  s.blend_time = 1.0;
  Ghost ghost(s);
  DeadReckoningState first;
  first.algorithm = A::kFvw;
  first.linear_velocity = {1, 0, 0};
  ghost.Correct(0, first);
  EXPECT_EQ(ghost.PositionCorrection(0.5), 0.0) << "nothing to blend after the first update";
  DeadReckoningState second = first;
  second.location_E = {2, 1, 0};
  second.linear_velocity = {0, 1, 0};
  ghost.Correct(2.0, second);
  // At the correction the display is still where the old track put it, (2, 0, 0): 1 m away.
  EXPECT_NEAR(ghost.PositionCorrection(2.0), 1.0, 1e-12);
  for (double t : {2.1, 2.5, 2.9, 3.0, 4.0}) {
    const double shown = (ghost.Pose(t).location_E - ghost.RawPose(t).location_E).norm();
    EXPECT_NEAR(ghost.PositionCorrection(t), shown, 1e-12) << t;
  }
  EXPECT_EQ(ghost.PositionCorrection(3.0), 0.0) << "blended in after blend_time";
  s.blend_time = 0;
  Ghost snapping(s);
  snapping.Correct(0, first);
  snapping.Correct(2.0, second);
  EXPECT_EQ(snapping.PositionCorrection(2.0), 0.0) << "a Ghost that snaps blends nothing";
}

// A manoeuvring vehicle, defined by its velocity: surge accelerating from 1 to 3 m/s, heading
// weaving with yaw rate 0.1·sin(0.05 t) (up to ±2 rad), depth oscillating ±5 m. Position is the
// integral of the velocity, taken with a fine Simpson rule, so truth is independent of DR code.
struct Manoeuvre {
  static double Surge(double t) { return 1 + 2 * std::min(t, 100.0) / 100.0; }
  static double SurgeRate(double t) { return t < 100.0 ? 0.02 : 0.0; }
  static double Yaw(double t) { return 2 * (1 - std::cos(0.05 * t)); }
  static double YawRate(double t) { return 0.1 * std::sin(0.05 * t); }
  static double Heave(double t) { return 0.1 * std::cos(0.02 * t); }  // down speed
  static Vector3 VelocityNed(double t) {
    return {Surge(t) * std::cos(Yaw(t)), Surge(t) * std::sin(Yaw(t)), Heave(t)};
  }
  static Vector3 AccelerationNed(double t) {
    const double u = Surge(t), du = SurgeRate(t), y = Yaw(t), r = YawRate(t);
    return {du * std::cos(y) - u * r * std::sin(y), du * std::sin(y) + u * r * std::cos(y),
            -0.002 * std::sin(0.02 * t)};
  }
};

struct TruthTrack {
  // Position at the frame times k·dt, by Simpson's rule over 8 sub-intervals per frame.
  std::vector<Vector3> positions;
  TruthTrack(double dt, int frames) {
    positions.push_back(Vector3::Zero());
    for (int k = 0; k < frames; ++k) {
      const int n = 8;
      const double h = dt / n;
      Vector3 sum = Vector3::Zero();
      for (int i = 0; i <= n; ++i) {
        const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        sum += w * Manoeuvre::VelocityNed(k * dt + i * h);
      }
      positions.push_back(positions.back() + sum * h / 3);
    }
  }
};

struct RunResult {
  int updates = 0;
  double worst_raw_margin = -1e9;    // max(raw error − bound)
  double worst_shown_margin = -1e9;  // max(blended error − bound)
  double worst_raw_error = 0;
};

// The Player/Ghost loop with one frame of latency: an update sent at frame k reaches the Ghost at
// frame k + 1. The bound is the threshold plus one frame's worth of motion.
RunResult RunManoeuvre(const GeodeticOrigin& origin, double dt, A algorithm,
                       PlayerSettings ps = PlayerSettings()) {
  const LocalTangentFrame frame(origin);
  ps.algorithm = algorithm;
  Player player(ps);
  Ghost ghost;
  const double duration = 200;
  const int frames = int(std::lround(duration / dt));
  const TruthTrack truth(dt, frames);
  RunResult result;
  bool pending = false;
  DeadReckoningState in_flight;
  for (int k = 0; k <= frames; ++k) {
    const double t = k * dt;
    EntityMotion m;
    m.location_E = frame.EcefFromNed(truth.positions[std::size_t(k)]);
    const Matrix3 R_NS = Eigen::AngleAxisd(Manoeuvre::Yaw(t), Vector3::UnitZ()).toRotationMatrix();
    m.R_ES = frame.R_EN() * R_NS;
    m.velocity_E = frame.R_EN() * Manoeuvre::VelocityNed(t);
    m.acceleration_E = frame.R_EN() * Manoeuvre::AccelerationNed(t);
    m.angular_velocity_S = {0, 0, Manoeuvre::YawRate(t)};
    if (pending) {
      ghost.Correct(t, in_flight);
      pending = false;
    }
    if (ghost.has_state()) {
      const double step_motion = Manoeuvre::VelocityNed(t).norm() * dt;
      // 1 mm covers float32 velocity and angle rounding over a heartbeat.
      const double bound = ps.position_threshold + step_motion + 1e-3;
      // While a correction fades in (blend time T) the display is the new track plus a shrinking
      // offset, so it may also carry the new track's own error growth over T, at most ½·a·T²
      // with |a| ≤ u·|r| + |du/dt| + |dw/dt| ≤ 3·0.1 + 0.02 + 0.002 m/s² for this manoeuvre.
      const double blend = GhostSettings().blend_time;
      const double shown_bound = bound + 0.5 * 0.322 * blend * blend;
      const double raw = (ghost.RawPose(t).location_E - m.location_E).norm();
      const double shown = (ghost.Pose(t).location_E - m.location_E).norm();
      result.worst_raw_margin = std::max(result.worst_raw_margin, raw - bound);
      result.worst_shown_margin = std::max(result.worst_shown_margin, shown - shown_bound);
      result.worst_raw_error = std::max(result.worst_raw_error, raw);
    }
    if (player.Check(t, m) != UpdateReason::kNone) {
      EntityStatePdu pdu;
      WriteDeadReckoningState(MakeDeadReckoningState(algorithm, m), &pdu);
      std::array<std::uint8_t, kEntityStatePduSize> bytes{};
      EncodeEntityState(pdu, bytes.data(), bytes.size());
      EntityStatePdu decoded;
      EXPECT_EQ(DecodeEntityState(bytes.data(), bytes.size(), &decoded), DecodeStatus::kOk);
      in_flight = DeadReckoningStateFromPdu(decoded);
      player.Sent(t, in_flight);
      pending = true;
      ++result.updates;
    }
  }
  return result;
}

TEST(PlayerGhost, GhostErrorStaysUnderThresholdPlusOneFrameOfMotion) {
  // Jolt's habit: the same scenario at three frame rates.
  for (double dt : {0.04, 0.02, 0.01}) {
    const RunResult r = RunManoeuvre({36.6, -121.9, 0}, dt, A::kRvw);
    EXPECT_LE(r.worst_raw_margin, 0.0) << "dt " << dt;
    EXPECT_LE(r.worst_shown_margin, 0.0) << "dt " << dt;
  }
  for (A algorithm : {A::kRpw, A::kFpw, A::kRvb, A::kRpb}) {
    const RunResult r = RunManoeuvre({36.6, -121.9, 0}, 0.02, algorithm);
    EXPECT_LE(r.worst_raw_margin, 0.0) << ToString(algorithm);
    EXPECT_LE(r.worst_shown_margin, 0.0) << ToString(algorithm);
  }
}

TEST(PlayerGhost, PositionThresholdAloneBoundsTheErrorNearItsValue) {
  // With the orientation trigger and the heartbeat out of the way the position error must climb
  // to the threshold (so the bound above is not met trivially) and still never pass it by more
  // than one frame's motion.
  PlayerSettings position_only;
  position_only.orientation_threshold = 3.2;  // > π: never triggers
  position_only.heartbeat = 1000;             // longer than the run
  for (A algorithm : {A::kRvw, A::kFpw, A::kRpb}) {
    for (double threshold : {1.0, PlayerSettings::Thesis(15.0).position_threshold}) {
      position_only.position_threshold = threshold;
      const RunResult r = RunManoeuvre({36.6, -121.9, 0}, 0.02, algorithm, position_only);
      EXPECT_LE(r.worst_raw_margin, 0.0) << ToString(algorithm) << " " << threshold;
      EXPECT_LE(r.worst_shown_margin, 0.0) << ToString(algorithm) << " " << threshold;
      EXPECT_GT(r.worst_raw_error, 0.9 * threshold) << ToString(algorithm) << " " << threshold;
    }
  }
}

TEST(PlayerGhost, SecondOrderAlgorithmsNeedFewerUpdatesThanFirstOrder) {
  const RunResult rvw = RunManoeuvre({36.6, -121.9, 0}, 0.02, A::kRvw);
  const RunResult fpw = RunManoeuvre({36.6, -121.9, 0}, 0.02, A::kFpw);
  EXPECT_LT(rvw.updates, fpw.updates);
  // And far fewer than the 10 001 frames: that is the point of dead reckoning.
  EXPECT_LT(rvw.updates, 200);
}

TEST(PlayerGhost, UpdateCountDoesNotDependOnWhereOnEarthOrOnTheFrameRate) {
  const int reference = RunManoeuvre({36.6, -121.9, 0}, 0.02, A::kRvw).updates;
  for (GeodeticOrigin origin :
       {GeodeticOrigin{0, 0, 0}, GeodeticOrigin{-70, 100, 0}, GeodeticOrigin{89.9, 10, 0}}) {
    EXPECT_NEAR(RunManoeuvre(origin, 0.02, A::kRvw).updates, reference, 2) << origin.latitude_deg;
  }
  EXPECT_NEAR(RunManoeuvre({36.6, -121.9, 0}, 0.01, A::kRvw).updates, reference, 0.1 * reference);
}

}  // namespace
}  // namespace avalon
