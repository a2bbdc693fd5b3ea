// UDP and the publisher/listener pair, on the loopback interface only (127.0.0.1).
#include <unistd.h>

#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "avalon/dis/listener.h"
#include "avalon/dis/publisher.h"
#include "avalon/dis/udp_transport.h"
#include "avalon/error.h"

namespace avalon {
namespace {

UdpSettings LoopbackReceiver() {
  UdpSettings s;
  s.mode = UdpMode::kUnicast;
  s.destination = "127.0.0.1";
  s.bind_address = "127.0.0.1";
  s.local_port = 0;  // a free port
  return s;
}

UdpSettings LoopbackSender(std::uint16_t port) {
  UdpSettings s;
  s.mode = UdpMode::kUnicast;
  s.destination = "127.0.0.1";
  s.destination_port = port;
  s.receive = false;
  return s;
}

// Loopback delivery is immediate in practice; poll a bounded number of times so that a lost
// datagram fails the test instead of hanging it.
template <typename Ready>
bool WaitFor(Ready ready) {
  for (int i = 0; i < 2000; ++i) {
    if (ready()) return true;
    usleep(500);
  }
  return false;
}

TEST(UdpSocket, DeliversADatagramOverLoopback) {
  UdpSocket receiver(LoopbackReceiver());
  ASSERT_NE(receiver.local_port(), 0);
  UdpSocket sender(LoopbackSender(receiver.local_port()));
  const std::array<std::uint8_t, 5> message{1, 2, 3, 4, 5};
  ASSERT_TRUE(sender.Send(message.data(), message.size()));
  std::array<std::uint8_t, 64> buffer{};
  std::ptrdiff_t n = -1;
  ASSERT_TRUE(WaitFor([&] { return (n = receiver.Receive(buffer.data(), buffer.size())) >= 0; }));
  ASSERT_EQ(n, 5);
  EXPECT_TRUE(std::equal(message.begin(), message.end(), buffer.begin()));
}

TEST(UdpSocket, ReceiveReturnsAtOnceWhenNothingIsPending) {
  UdpSocket receiver(LoopbackReceiver());
  std::array<std::uint8_t, 64> buffer{};
  for (int i = 0; i < 100; ++i) EXPECT_EQ(receiver.Receive(buffer.data(), buffer.size()), -1);
  EXPECT_EQ(receiver.receive_errors(), 0u);
}

TEST(UdpSocket, ReportsTheFullSizeOfACutDatagram) {
  UdpSocket receiver(LoopbackReceiver());
  UdpSocket sender(LoopbackSender(receiver.local_port()));
  const std::vector<std::uint8_t> big(300, 0xAB);
  ASSERT_TRUE(sender.Send(big.data(), big.size()));
  std::array<std::uint8_t, 100> buffer{};
  std::ptrdiff_t n = -1;
  ASSERT_TRUE(WaitFor([&] { return (n = receiver.Receive(buffer.data(), buffer.size())) >= 0; }));
  EXPECT_EQ(n, 300);
}

TEST(UdpSocket, BroadcastModeSetsUpAndSends) {
  // SO_BROADCAST on a socket sending to 127.0.0.1: the broadcast path without leaving loopback.
  UdpSocket receiver(LoopbackReceiver());
  UdpSettings s = LoopbackSender(receiver.local_port());
  s.mode = UdpMode::kBroadcast;
  UdpSocket sender(s);
  const std::array<std::uint8_t, 1> one{42};
  EXPECT_TRUE(sender.Send(one.data(), one.size()));
  std::array<std::uint8_t, 8> buffer{};
  EXPECT_TRUE(WaitFor([&] { return receiver.Receive(buffer.data(), buffer.size()) == 1; }));
}

TEST(UdpSocket, RejectsBadSettingsNamingTheField) {
  auto field_of = [](const UdpSettings& s) -> std::string {
    try {
      UdpSocket socket(s);
    } catch (const ConfigError& e) {
      return e.field();
    }
    return "accepted";
  };
  UdpSettings s = LoopbackSender(3000);
  s.destination = "300.1.2.3";
  EXPECT_EQ(field_of(s), "destination");
  s = LoopbackSender(3000);
  s.destination = "127.0.0.1; rm -rf /";
  EXPECT_EQ(field_of(s), "destination");
  s = LoopbackSender(3000);
  s.bind_address = "localhost";
  EXPECT_EQ(field_of(s), "bind_address");
  s = LoopbackSender(3000);
  s.mode = UdpMode::kMulticast;  // 127.0.0.1 is not a group
  EXPECT_EQ(field_of(s), "destination");
  s = LoopbackSender(3000);
  s.destination = "239.1.2.3";  // a group, but unicast mode: checked before any socket exists
  EXPECT_EQ(field_of(s), "mode");
  s = LoopbackSender(0);
  EXPECT_EQ(field_of(s), "destination_port");
  s = LoopbackSender(3000);
  s.mode = UdpMode::kMulticast;
  s.destination = "239.1.2.3";
  s.multicast_ttl = 256;
  EXPECT_EQ(field_of(s), "multicast_ttl");
}

constexpr GeodeticOrigin kOrigin{36.6, -121.9, 0};

VehicleState StateAt(double time, const Vector3& position_ned, double yaw, double surge) {
  VehicleState s;
  s.time = time;
  s.position_ned = position_ned;
  s.R_NS = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
  s.nu << surge, 0, 0, 0, 0, 0;
  return s;
}

struct Pair {
  DisListener listener;
  DisPublisher publisher;
  int dsrv;
  int submarine;
  Pair(std::uint8_t publisher_exercise, std::uint8_t listener_exercise)
      : listener(MakeListener(listener_exercise)),
        publisher(MakePublisher(publisher_exercise, listener.local_port())) {
    DisEntitySettings d;
    d.id = {1, 2, 1};
    d.type = kDsrvEntityType;
    d.marking = "DSRV-1";
    dsrv = publisher.AddEntity(d);
    DisEntitySettings s;
    s.id = {1, 2, 2};
    s.type = kSubmarineEntityType;
    s.marking = "SUB";
    s.player.algorithm = DeadReckoningAlgorithm::kStatic;
    submarine = publisher.AddEntity(s);
  }
  static DisListener MakeListener(std::uint8_t exercise) {
    DisListenerSettings s;
    s.exercise_id = exercise;
    s.origin = kOrigin;
    s.udp = LoopbackReceiver();
    return DisListener(s);
  }
  static DisPublisher MakePublisher(std::uint8_t exercise, std::uint16_t port) {
    DisPublisherSettings s;
    s.exercise_id = exercise;
    s.origin = kOrigin;
    s.udp = LoopbackSender(port);
    return DisPublisher(s);
  }
  bool PollUntil(double now, std::size_t count) {
    return WaitFor([&] {
      listener.Poll(now);
      return listener.entities().size() >= count;
    });
  }
};

TEST(DisPublisherListener, InstructorStationSeesBothVehiclesWhereTheyAre) {
  Pair pair(1, 1);
  const VehicleState dsrv = StateAt(0, {120, -40, 55}, 0.8, 1.5);
  const VehicleState sub = StateAt(0, {150, -30, 60}, -2.0, 0);
  EXPECT_EQ(pair.publisher.Publish(pair.dsrv, dsrv), UpdateReason::kFirst);
  EXPECT_EQ(pair.publisher.Publish(pair.submarine, sub), UpdateReason::kFirst);
  ASSERT_TRUE(pair.PollUntil(0, 2));
  const RemoteEntity* d = pair.listener.Find({1, 2, 1});
  const RemoteEntity* s = pair.listener.Find({1, 2, 2});
  ASSERT_NE(d, nullptr);
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(d->Marking(), "DSRV-1");
  EXPECT_EQ(d->type, kDsrvEntityType);
  EXPECT_EQ(s->Marking(), "SUB");
  EXPECT_EQ(s->type, kSubmarineEntityType);
  EXPECT_EQ(s->algorithm, DeadReckoningAlgorithm::kStatic);
  // Location is double on the wire: the NED round trip is exact to well under a millimetre.
  EXPECT_LT((d->position_ned - dsrv.position_ned).norm(), 1e-6);
  EXPECT_LT((s->position_ned - sub.position_ned).norm(), 1e-6);
  // Angles are float32: 1e-5 rad.
  EXPECT_NEAR(d->attitude.yaw, 0.8, 1e-5);
  EXPECT_NEAR(s->attitude.yaw, -2.0, 1e-5);
  EXPECT_LT((d->velocity_ned - dsrv.R_NS * Vector3(1.5, 0, 0)).norm(), 1e-5);
  // Seconds later the DSRV's Ghost has moved on with it (dead reckoning at 1.5 m/s).
  pair.listener.Refresh(2.0);
  d = pair.listener.Find({1, 2, 1});
  EXPECT_LT((d->position_ned - (dsrv.position_ned + dsrv.R_NS * Vector3(3.0, 0, 0))).norm(), 1e-4);
}

TEST(DisPublisherListener, ExerciseFilterHidesOtherExercises) {
  Pair pair(2, 1);
  pair.publisher.Publish(pair.dsrv, StateAt(0, {0, 0, 10}, 0, 1));
  EXPECT_FALSE(pair.PollUntil(0, 1));
  EXPECT_TRUE(pair.listener.entities().empty());
  EXPECT_EQ(pair.listener.statistics().other_exercise, 1u);
}

TEST(DisPublisherListener, DeactivatedEntityLeavesAndSilentOneTimesOut) {
  Pair pair(1, 1);
  pair.publisher.Publish(pair.dsrv, StateAt(0, {0, 0, 10}, 0, 1));
  pair.publisher.Publish(pair.submarine, StateAt(0, {30, 0, 50}, 0, 0));
  ASSERT_TRUE(pair.PollUntil(0, 2));
  ASSERT_TRUE(pair.publisher.Deactivate(pair.dsrv, 1.0));
  ASSERT_TRUE(WaitFor([&] {
    pair.listener.Poll(1.0);
    return pair.listener.entities().size() == 1;
  }));
  EXPECT_EQ(pair.listener.Find({1, 2, 1}), nullptr);
  EXPECT_EQ(pair.listener.statistics().deactivated, 1u);
  // The submarine stays silent: kept through the 12 s timeout, dropped after it.
  pair.listener.Poll(11.9);
  EXPECT_NE(pair.listener.Find({1, 2, 2}), nullptr);
  pair.listener.Poll(12.1);
  EXPECT_EQ(pair.listener.Find({1, 2, 2}), nullptr);
  EXPECT_EQ(pair.listener.statistics().timed_out, 1u);
}

TEST(DisPublisherListener, HeartbeatKeepsASlowVehicleAlive) {
  Pair pair(1, 1);
  // A bottomed submarine published every 0.5 s for 60 s: heartbeats at 5 s keep it shown.
  int sent = 0;
  for (int k = 0; k <= 120; ++k) {
    const double t = 0.5 * k;
    if (pair.publisher.Publish(pair.submarine, StateAt(t, {30, 0, 50}, 0, 0)) !=
        UpdateReason::kNone) {
      ++sent;
    }
    pair.listener.Poll(t);
    if (t > 0.5) {
      EXPECT_NE(pair.listener.Find({1, 2, 2}), nullptr) << t;
    }
  }
  EXPECT_EQ(sent, 13);  // t = 0, 5, ..., 60
}

TEST(DisPublisherListener, StationElsewhereSeesTheEntityWhereItIsOnEarth) {
  // The publisher's scene origin is 0.001° north of the station's. On the meridian at the equator
  // 0.001° is M·π/180·0.001 with M = a(1−e²) = 6 335 439 m: 110.574 m north.
  DisListenerSettings ls;
  ls.origin = {0, 0, 0};
  ls.udp = LoopbackReceiver();
  DisListener listener(ls);
  DisPublisherSettings ps;
  ps.origin = {0.001, 0, 0};
  ps.udp = LoopbackSender(listener.local_port());
  DisPublisher publisher(ps);
  const int e = publisher.AddEntity(DisEntitySettings());
  publisher.Publish(e, StateAt(0, Vector3::Zero(), 0, 0));
  ASSERT_TRUE(WaitFor([&] {
    listener.Poll(0);
    return !listener.entities().empty();
  }));
  const Vector3 p = listener.entities().front().position_ned;
  EXPECT_NEAR(p.x(), 110.574, 2e-3);
  EXPECT_NEAR(p.y(), 0, 1e-6);
  EXPECT_NEAR(p.z(), 0, 2e-3);  // the tangent plane drops 110.6²/2R ≈ 1 mm
}

TEST(DisPublisher, RefusesBadEntitiesAndNonFiniteStates) {
  DisPublisherSettings ps;
  ps.udp = LoopbackSender(9);
  DisPublisher publisher(ps);
  DisEntitySettings e;
  e.marking = "TWELVE-CHARS";
  EXPECT_THROW(publisher.AddEntity(e), ConfigError);
  e.marking = "BAD\n";
  EXPECT_THROW(publisher.AddEntity(e), ConfigError);
  e.marking = "OK";
  const int index = publisher.AddEntity(e);
  EXPECT_THROW(publisher.AddEntity(e), ConfigError) << "duplicate id";
  VehicleState bad = StateAt(0, {0, 0, 0}, 0, 0);
  bad.position_ned.x() = std::nan("");
  EXPECT_EQ(publisher.Publish(index, bad), UpdateReason::kNone);
  EXPECT_EQ(publisher.Publish(99, StateAt(0, {0, 0, 0}, 0, 0)), UpdateReason::kNone);
  EXPECT_EQ(publisher.rejected_states(), 2u);
  EXPECT_EQ(publisher.pdus_sent(), 0u);
  ps.exercise_id = 0;
  EXPECT_THROW(DisPublisher{ps}, ConfigError);
}

}  // namespace
}  // namespace avalon
