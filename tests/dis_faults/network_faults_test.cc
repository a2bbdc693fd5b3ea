// What a DIS station promises when the network between Player and Ghost misbehaves: 30 % loss,
// reordering, duplication, 500 ms of delay and a 10 s outage (FaultyLink, in simulated time), and
// hostile traffic (a flood, spoofed IDs, lying variable-parameter counts). docs/dis.md, "Network
// faults", states each promise and its bound; each test below checks one.
//
// The vehicle flies an analytic circle (speed v, radius R, yaw rate ω = v/R), so the truth at any
// instant is a formula and the bounds follow from its speed v, acceleration a = v²/R and jerk
// j = v³/R² alone. Every clock is simulated: the same seed gives the same run, in milliseconds.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "avalon/dis/entity_state_pdu.h"
#include "avalon/dis/fault_transport.h"
#include "avalon/dis/geodesy.h"
#include "avalon/dis/listener.h"
#include "avalon/dis/publisher.h"
#include "avalon/dis/udp_transport.h"
#include "avalon/error.h"

namespace avalon {
namespace {

constexpr double kPi = 3.14159265358979323846;
const GeodeticOrigin kOrigin{36.6, -121.9, 0};
constexpr double kFrame = 1.0 / 50;  // the station's and the simulation's frame [s]

// A circle in the horizontal plane at 30 m depth, starting heading north.
struct Circle {
  double v = 3.0;   // [m/s]
  double R = 10.0;  // [m]
  double w() const { return v / R; }
  double acceleration() const { return v * v / R; }
  double jerk() const { return v * w() * w(); }
  Vector3 Position(double t) const {
    return {R * std::sin(w() * t), R * (1 - std::cos(w() * t)), 30};
  }
  Vector3 Velocity(double t) const { return {v * std::cos(w() * t), v * std::sin(w() * t), 0}; }
  Vector3 Acceleration(double t) const {
    return {-acceleration() * std::sin(w() * t), acceleration() * std::cos(w() * t), 0};
  }
  Matrix3 R_NS(double t) const {
    return Eigen::AngleAxisd(w() * t, Vector3::UnitZ()).toRotationMatrix();
  }
};

// A straight line north at v, for the "never backwards" checks.
struct Line {
  double v = 2.0;
  Vector3 Position(double t) const { return {v * t, 0, 30}; }
};

EntityMotion MotionOnCircle(const LocalTangentFrame& frame, const Circle& c, double t) {
  EntityMotion m;
  m.location_E = frame.EcefFromNed(c.Position(t));
  m.R_ES = frame.R_EN() * c.R_NS(t);
  m.velocity_E = frame.R_EN() * c.Velocity(t);
  m.acceleration_E = frame.R_EN() * c.Acceleration(t);
  m.angular_velocity_S = Vector3(0, 0, c.w());
  return m;
}

// The bound on a Ghost's raw dead-reckoned position error (docs/dis.md): the newest PDU it has
// was sent d earlier than it arrived and is τ old on the receiver's clock. Its track is the
// sender's own copy, so while it is the newest PDU sent, the error is under the threshold plus a
// frame of motion; whatever it is, the DRM_RVW track of an exact state departs from a motion of
// jerk j by at most j τ³/6, plus j·Δt·τ²/4 for the acceleration the sender estimates over one
// frame Δt. Arriving d late, the track runs d behind: v·d more. 1 mm for float32 velocities.
double RawBound(const Circle& c, double threshold, double tau, double delay) {
  const double dr = c.jerk() * tau * tau * tau / 6 + c.jerk() * kFrame * tau * tau / 4;
  return std::max(threshold + c.v * kFrame, dr) + c.v * delay + 1e-3;
}

struct RunSettings {
  NetworkFaults faults;
  double duration = 120;
  double silent_after = 1e9;  // the sender stops publishing at this time [s]
  GhostSettings ghost;
  PlayerSettings player;
};

struct RunResult {
  FaultyLink::Statistics link;
  DisListener::Statistics listener;
  int frames_seen = 0;               // frames in which the entity was shown
  double worst_raw = 0;              // largest raw error [m]
  double worst_raw_margin = -1e9;    // max over frames of (raw error − RawBound)
  double worst_shown_margin = -1e9;  // max of (shown error − RawBound − fading correction)
  double worst_step_margin = -1e9;   // max of (shown step − allowed step)
  double worst_shown = 0;
  bool timestamps_increase = true;
  double last_seen = -1;         // last frame the entity was shown [s]
  double last_arrival = -1;      // last time a PDU of it was applied [s]
  std::vector<double> appeared;  // times it (re)appeared
};

// Player → FaultyLink → listener, frame by frame on one simulated clock.
RunResult RunThroughLink(const RunSettings& rs, const Circle& c = {}) {
  DisPublisherSettings pub;
  pub.origin = kOrigin;
  pub.udp.mode = UdpMode::kUnicast;
  pub.udp.destination = "127.0.0.1";
  pub.udp.destination_port = 9;  // discard: the PDUs go through the FaultyLink instead
  pub.udp.receive = false;
  DisPublisher publisher(pub);
  DisEntitySettings es;
  es.id = {1, 2, 3};
  es.player = rs.player;
  const int handle = publisher.AddEntity(es);
  const double threshold = es.player.position_threshold;

  DisListenerSettings ls;
  ls.origin = kOrigin;
  ls.ghost = rs.ghost;
  DisListener listener = DisListener::WithoutSocket(ls);
  FaultyLink link(rs.faults);
  const LocalTangentFrame& frame = publisher.frame();

  RunResult out;
  bool shown_before = false;
  Vector3 last_shown = Vector3::Zero();
  std::uint32_t last_timestamp = 0;
  double last_tc = -1e9, correction = 0;  // the correction being faded in, and when it began
  const double T = rs.ghost.blend_time;
  const int frames = int(std::lround(rs.duration / kFrame));
  for (int k = 0; k <= frames; ++k) {
    const double now = k * kFrame;
    const Vector3 truth = c.Position(now);
    const Ghost* before = listener.FindGhost(es.id);
    const double update_before = before ? before->last_update_time() : -1;
    const RemoteEntity* shown_entity = listener.Find(es.id);
    const double shown_error_before =
        shown_entity ? (shown_entity->position_ned - truth).norm() : 0;
    link.Deliver(now, [&](const std::uint8_t* d, std::size_t n) { listener.Ingest(d, n, now); });
    listener.Refresh(now);
    const RemoteEntity* e = listener.Find(es.id);
    if (e != nullptr) {
      const Ghost& g = *listener.FindGhost(es.id);
      const double tau = now - g.state_time();
      // The latency the station could not see: the quickest trip it has seen so far.
      const double unseen_latency = g.state_time() - DisTimestampSeconds(e->timestamp);
      const double bound = RawBound(c, threshold, tau, unseen_latency);
      const double fading_before = correction;
      if (g.last_update_time() != update_before) {
        out.last_arrival = now;
        if (before != nullptr) {
          // A correction: what the blend fades in is at most the error shown until now plus the
          // new track's own error.
          correction = shown_error_before + bound;
          last_tc = now;
        } else {
          correction = 0;
          out.appeared.push_back(now);
        }
      }
      const double raw = (frame.NedFromEcef(g.RawPose(now).location_E) - truth).norm();
      const double shown = (e->position_ned - truth).norm();
      const double x = std::clamp((now - last_tc) / T, 0.0, 1.0);
      const double fading = correction * (1 - x * x * (3 - 2 * x));
      out.worst_raw = std::max(out.worst_raw, raw);
      out.worst_shown = std::max(out.worst_shown, shown);
      out.worst_raw_margin = std::max(out.worst_raw_margin, raw - bound);
      out.worst_shown_margin = std::max(out.worst_shown_margin, shown - bound - fading);
      if (shown_before) {
        // The shown pose moves by the track's speed (v0 + a0·τ for DRM_RVW) and by the fading of
        // the correction, whose slope is at most 1.5/T (smoothstep).
        const double step = (e->position_ned - last_shown).norm();
        const double allowed = (c.v + c.acceleration() * (tau + kFrame)) * kFrame +
                               1.5 * std::max(correction, fading_before) * kFrame / T + 1e-3;
        out.worst_step_margin = std::max(out.worst_step_margin, step - allowed);
        if (e->timestamp != last_timestamp &&
            ((e->timestamp >> 1) - (last_timestamp >> 1)) >= 0x40000000u) {
          out.timestamps_increase = false;
        }
      }
      last_shown = e->position_ned;
      last_timestamp = e->timestamp;
      shown_before = true;
      ++out.frames_seen;
      out.last_seen = now;
    } else {
      shown_before = false;
    }
    if (now < rs.silent_after &&
        publisher.Publish(handle, now, MotionOnCircle(frame, c, now)) != UpdateReason::kNone) {
      link.Send(publisher.last_pdu(), publisher.last_pdu_size(), now);
    }
  }
  out.link = link.statistics();
  out.listener = listener.statistics();
  return out;
}

void ExpectPromisesKept(const RunResult& r) {
  EXPECT_LE(r.worst_raw_margin, 0.0) << "raw Ghost error past its bound";
  EXPECT_LE(r.worst_shown_margin, 0.0) << "shown error past its bound";
  EXPECT_LE(r.worst_step_margin, 0.0) << "the shown Ghost jumped";
  EXPECT_TRUE(r.timestamps_increase) << "a Ghost went back to an older PDU";
}

TEST(FaultyLink, RejectsBadSettingsNamingTheField) {
  const auto field_of = [](NetworkFaults f) {
    try {
      FaultyLink link(f);
    } catch (const ConfigError& e) {
      return e.field();
    }
    return std::string();
  };
  NetworkFaults f;
  f.loss = 1.5;
  EXPECT_EQ(field_of(f), "loss");
  f = {};
  f.delay = -1;
  EXPECT_EQ(field_of(f), "delay");
  f = {};
  f.duplication = std::nan("");
  EXPECT_EQ(field_of(f), "duplication");
  f = {};
  f.outage_start = 5;
  f.outage_end = 4;
  EXPECT_EQ(field_of(f), "outage_end");
}

TEST(FaultyLink, DoesWhatItIsToldAndNothingElse) {
  NetworkFaults f;
  f.loss = 0.3;
  f.duplication = 0.2;
  f.reorder = 0.1;
  f.delay = 0.5;
  f.seed = 42;
  FaultyLink link(f);
  std::vector<int> arrived;
  const int n = 10000;
  for (int i = 0; i < n; ++i) {
    const std::uint8_t byte[2] = {std::uint8_t(i & 0xFF), std::uint8_t(i >> 8)};
    link.Send(byte, 2, i * 0.01);
    link.Deliver(i * 0.01, [&](const std::uint8_t* d, std::size_t size) {
      ASSERT_EQ(size, 2u);
      arrived.push_back(d[0] | d[1] << 8);
    });
    // Nothing arrives before its delay.
    if (!arrived.empty()) {
      EXPECT_LE(arrived.back() * 0.01 + f.delay, i * 0.01 + 1e-9);
    }
  }
  link.Deliver(1e9,
               [&](const std::uint8_t* d, std::size_t) { arrived.push_back(d[0] | d[1] << 8); });
  const FaultyLink::Statistics& s = link.statistics();
  // Binomial counts within 5 standard deviations of their means.
  const auto near = [&](double count, double p, double of) {
    EXPECT_NEAR(count, p * of, 5 * std::sqrt(of * p * (1 - p)));
  };
  near(double(s.lost), 0.3, n);
  near(double(s.duplicated), 0.2, double(n - s.lost));
  near(double(s.reordered), 0.1, double(n - s.lost));
  EXPECT_EQ(arrived.size(), n - s.lost + s.duplicated);
  EXPECT_EQ(link.in_flight(), 0u);
  int out_of_order = 0;
  for (std::size_t i = 1; i < arrived.size(); ++i) out_of_order += arrived[i] < arrived[i - 1];
  EXPECT_GT(out_of_order, 0);
}

TEST(FaultyLink, LosesEverythingSentInTheOutageAndNothingElse) {
  NetworkFaults f;
  f.outage_start = 1.0;
  f.outage_end = 2.0;
  FaultyLink link(f);
  int arrived = 0;
  for (int i = 0; i < 300; ++i) {
    const std::uint8_t byte = 0;
    link.Send(&byte, 1, i * 0.01);
    link.Deliver(i * 0.01, [&](const std::uint8_t*, std::size_t) { ++arrived; });
  }
  EXPECT_EQ(link.statistics().outage, 100u);
  EXPECT_EQ(arrived, 200);
}

TEST(NetworkFaults, PerfectLinkKeepsTheGhostWithinTheThresholdPlusAFrame) {
  const RunResult r = RunThroughLink({});
  ExpectPromisesKept(r);
  EXPECT_GT(r.worst_raw, 0.5) << "the bound must not be slack";
  EXPECT_EQ(r.listener.stale, 0u);
}

TEST(NetworkFaults, ThirtyPercentLossBoundsTheErrorByTheAgeOfTheNewestPduReceived) {
  RunSettings rs;
  rs.faults.loss = 0.3;
  rs.faults.seed = 3;
  const RunResult r = RunThroughLink(rs);
  EXPECT_GT(r.link.lost, 0.2 * double(r.link.sent));
  ExpectPromisesKept(r);
  // A lost update is not resent: the Ghost's error passes the threshold, which is why the bound
  // grows with the age of the newest PDU received.
  EXPECT_GT(r.worst_raw, 1.2);
}

TEST(NetworkFaults, HalfASecondOfDelayAddsSpeedTimesDelayToTheBound) {
  RunSettings rs;
  rs.faults.delay = 0.5;
  const RunResult r = RunThroughLink(rs);
  ExpectPromisesKept(r);
  EXPECT_GT(r.worst_raw, RunThroughLink({}).worst_raw + 0.25 * 3.0 * 0.5)
      << "the delay's share is real";
}

TEST(NetworkFaults, ReorderedAndDuplicatedPdusNeverMoveAGhostBackwards) {
  RunSettings rs;
  rs.faults.reorder = 0.3;
  rs.faults.reorder_delay = 1.5;  // three heartbeats: the next PDUs overtake a held-back one
  rs.player.heartbeat = 0.5;
  rs.faults.duplication = 0.3;
  rs.faults.duplicate_delay = 0.3;
  rs.faults.seed = 5;
  const RunResult r = RunThroughLink(rs);
  ExpectPromisesKept(r);
  EXPECT_GT(r.link.reordered, 5u);
  EXPECT_GT(r.link.duplicated, 5u);
  // Every duplicate and every overtaken PDU was refused, nothing else.
  EXPECT_GT(r.listener.stale, r.link.duplicated);
  EXPECT_EQ(r.listener.accepted + r.listener.stale, r.link.delivered);
}

TEST(NetworkFaults, AllFaultsTogether) {
  RunSettings rs;
  rs.faults.loss = 0.3;
  rs.faults.delay = 0.5;
  rs.faults.reorder = 0.2;
  rs.faults.duplication = 0.2;
  rs.faults.outage_start = 50;
  rs.faults.outage_end = 60;
  rs.faults.seed = 9;
  ExpectPromisesKept(RunThroughLink(rs));
}

TEST(NetworkFaults, OldPdusOnAStraightLineNeverPullTheGhostBack) {
  // Straight north at 2 m/s: the shown north coordinate may only grow, whatever arrives late.
  DisPublisherSettings pub;
  pub.origin = kOrigin;
  pub.udp.mode = UdpMode::kUnicast;
  pub.udp.destination = "127.0.0.1";
  pub.udp.destination_port = 9;
  pub.udp.receive = false;
  DisPublisher publisher(pub);
  DisEntitySettings es;
  es.player.heartbeat = 0.2;  // many PDUs, so that many overtake each other
  const int handle = publisher.AddEntity(es);
  DisListenerSettings ls;
  ls.origin = kOrigin;
  DisListener listener = DisListener::WithoutSocket(ls);
  NetworkFaults f;
  f.reorder = 0.5;
  f.reorder_delay = 1.0;
  f.duplication = 0.5;
  f.duplicate_delay = 0.7;
  FaultyLink link(f);
  const Line line;
  double last_north = -1e9;
  for (int k = 0; k <= 3000; ++k) {
    const double now = k * kFrame;
    link.Deliver(now, [&](const std::uint8_t* d, std::size_t n) { listener.Ingest(d, n, now); });
    listener.Refresh(now);
    if (const RemoteEntity* e = listener.Find(es.id)) {
      ASSERT_GE(e->position_ned.x(), last_north - 1e-6) << "at " << now << " s";
      last_north = e->position_ned.x();
    }
    EntityMotion m;
    m.location_E = publisher.frame().EcefFromNed(line.Position(now));
    m.R_ES = publisher.frame().R_EN();
    m.velocity_E = publisher.frame().R_EN() * Vector3(line.v, 0, 0);
    if (publisher.Publish(handle, now, m) != UpdateReason::kNone) {
      link.Send(publisher.last_pdu(), publisher.last_pdu_size(), now);
    }
  }
  EXPECT_GT(listener.statistics().stale, 100u);
}

TEST(NetworkFaults, SilentEntityTimesOutAtTheHeartbeatCutoff) {
  RunSettings rs;
  rs.silent_after = 40;
  rs.duration = 70;
  const RunResult r = RunThroughLink(rs);
  // Dropped at the first frame past last arrival + 2.4 × 5 s, not before.
  EXPECT_NEAR(r.last_seen, r.last_arrival + rs.ghost.timeout, kFrame + 1e-9);
  EXPECT_LE(r.last_seen, r.last_arrival + rs.ghost.timeout);
  EXPECT_EQ(r.listener.timed_out, 1u);
}

TEST(NetworkFaults, TenSecondOutageUnderTheTimeoutBlendsBackWithoutAJump) {
  // Kept when the outage plus an interval between updates on each side is under the timeout:
  // 10 s + 2 × 0.5 s of heartbeat < 12 s.
  RunSettings rs;
  rs.faults.outage_start = 50;
  rs.faults.outage_end = 60;
  rs.player.heartbeat = 0.5;
  const RunResult r = RunThroughLink(rs);
  ExpectPromisesKept(r);
  EXPECT_EQ(r.listener.timed_out, 0u);
  EXPECT_EQ(r.appeared.size(), 1u) << "kept through the outage";
  // Ten seconds of dead reckoning a circle: the Ghost was far off, and came back.
  EXPECT_GT(r.worst_shown, 10.0);
}

TEST(NetworkFaults, TenSecondOutagePastTheTimeoutDropsTheEntityAndItReappearsWhereItIs) {
  RunSettings rs;
  rs.faults.outage_start = 50;
  rs.faults.outage_end = 60;
  rs.ghost.timeout = 7;  // the thesis's
  const RunResult r = RunThroughLink(rs);
  ExpectPromisesKept(r);
  EXPECT_EQ(r.listener.timed_out, 1u);
  ASSERT_EQ(r.appeared.size(), 2u);
  EXPECT_GE(r.appeared[1], 60.0);
  EXPECT_LT(r.appeared[1], 60.0 + 5.0 + kFrame) << "back by the next heartbeat at the latest";
}

// --- Hostile traffic -------------------------------------------------------------------------

std::vector<std::uint8_t> Encoded(const EntityStatePdu& pdu) {
  std::vector<std::uint8_t> bytes(pdu.WireSize());
  EXPECT_EQ(EncodeEntityState(pdu, bytes.data(), bytes.size()), bytes.size());
  return bytes;
}

EntityStatePdu PduAt(const LocalTangentFrame& frame, const EntityId& id, std::uint8_t exercise,
                     const Vector3& p_N, double time) {
  EntityStatePdu pdu;
  pdu.exercise_id = exercise;
  pdu.entity_id = id;
  pdu.location = frame.EcefFromNed(p_N);
  pdu.timestamp = DisTimestamp(time, false);
  pdu.dead_reckoning_algorithm = DeadReckoningAlgorithm::kStatic;
  return pdu;
}

TEST(HostileTraffic, SpoofedIdsFromAnotherExerciseOrSiteAreIgnoredAsConfigured) {
  DisListenerSettings ls;
  ls.origin = kOrigin;
  ls.exercise_id = 1;
  ls.accepted_sites = {1};
  DisListener listener = DisListener::WithoutSocket(ls);
  const LocalTangentFrame& frame = listener.frame();
  const EntityId genuine{1, 2, 3};
  auto bytes = Encoded(PduAt(frame, genuine, 1, {10, 0, 30}, 1.0));
  listener.Ingest(bytes.data(), bytes.size(), 1.0);
  ASSERT_NE(listener.Find(genuine), nullptr);
  // The same ID in another exercise, and another site's entity, each far away and newer.
  bytes = Encoded(PduAt(frame, genuine, 2, {500, 0, 30}, 2.0));
  listener.Ingest(bytes.data(), bytes.size(), 2.0);
  bytes = Encoded(PduAt(frame, {7, 2, 3}, 1, {500, 0, 30}, 2.0));
  listener.Ingest(bytes.data(), bytes.size(), 2.0);
  listener.Refresh(2.0);
  EXPECT_EQ(listener.entities().size(), 1u);
  EXPECT_LT((listener.Find(genuine)->position_ned - Vector3(10, 0, 30)).norm(), 1e-6);
  EXPECT_EQ(listener.statistics().other_exercise, 1u);
  EXPECT_EQ(listener.statistics().other_site, 1u);
  // With no site list every site is accepted (the default).
  DisListenerSettings open = ls;
  open.accepted_sites.clear();
  DisListener any = DisListener::WithoutSocket(open);
  any.Ingest(bytes.data(), bytes.size(), 2.0);
  EXPECT_NE(any.Find({7, 2, 3}), nullptr);
}

TEST(HostileTraffic, AVariableParameterCountPastTheDatagramIsRejected) {
  DisListenerSettings ls;
  ls.origin = kOrigin;
  DisListener listener = DisListener::WithoutSocket(ls);
  EntityStatePdu pdu = PduAt(listener.frame(), {1, 2, 3}, 1, {0, 0, 30}, 1.0);
  pdu.variable_parameter_count = 1;
  std::vector<std::uint8_t> bytes = Encoded(pdu);
  ASSERT_EQ(bytes.size(), kEntityStatePduSize + kVariableParameterSize);
  // The count octet (offset 19) claims 3 records; the datagram and its stated length hold one.
  bytes[19] = 3;
  listener.Ingest(bytes.data(), bytes.size(), 1.0);
  EXPECT_TRUE(listener.entities().empty());
  EXPECT_EQ(listener.statistics().malformed, 1u);
  // Length and datagram agree on three records, but the datagram is cut after one.
  bytes[8] = 0;
  bytes[9] = std::uint8_t(kEntityStatePduSize + 3 * kVariableParameterSize);
  listener.Ingest(bytes.data(), bytes.size(), 1.0);
  EXPECT_TRUE(listener.entities().empty());
  EXPECT_EQ(listener.statistics().malformed, 2u);
}

// A flood on loopback (bounded: a few thousand datagrams to 127.0.0.1): each Poll does at most
// max_datagrams_per_poll datagrams' work and says when it stopped there. The frame time this
// buys is measured in dis_flood_benchmark, not here.
TEST(HostileTraffic, AFloodIsWorkedOffAtMostTheLimitPerPollAndReported) {
  DisListenerSettings ls;
  ls.origin = kOrigin;
  ls.udp.mode = UdpMode::kUnicast;
  ls.udp.bind_address = "127.0.0.1";
  ls.udp.local_port = 0;
  ls.max_datagrams_per_poll = 100;
  DisListener listener(ls);
  UdpSettings tx;
  tx.mode = UdpMode::kUnicast;
  tx.destination = "127.0.0.1";
  tx.destination_port = listener.local_port();
  tx.receive = false;
  UdpSocket sender(tx);
  // 100,000 PDUs per second is 2,000 per 50 Hz frame; send one frame's worth of new entities.
  const LocalTangentFrame& frame = listener.frame();
  int sent = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto bytes =
        Encoded(PduAt(frame, {1, 9, std::uint16_t(i + 1)}, 1, {double(i), 0, 30}, 1.0));
    sent += sender.Send(bytes.data(), bytes.size());
  }
  ASSERT_GT(sent, 1000);
  std::uint64_t before = 0;
  for (int poll = 0; poll < 5; ++poll) {
    listener.Poll(1.0 + poll * kFrame);
    const std::uint64_t worked = listener.statistics().datagrams - before;
    before = listener.statistics().datagrams;
    EXPECT_LE(worked, 100u);
  }
  // The kernel's receive buffer holds more than 100 of them: the first polls stopped at the limit.
  EXPECT_GE(listener.statistics().poll_limit_hits, 1u);
  EXPECT_LE(listener.entities().size(), std::size_t(ls.max_entities));
}

}  // namespace
}  // namespace avalon
