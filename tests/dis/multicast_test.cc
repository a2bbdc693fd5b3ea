// DIS over multicast on the loopback interface, between two processes: a plain datagram, then a
// thousand-vehicle fleet (one HydrodynamicsFleet, Player thresholds) published by a child process
// and heard, every entity, by an instructor-station listener in this one.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "avalon/dis/listener.h"
#include "avalon/dis/udp_transport.h"
#include "fleet_scene.h"

namespace avalon {
namespace {

// An administratively scoped group (RFC 2365), joined and sent on 127.0.0.1 with loopback on:
// the datagrams never leave the host.
UdpSettings LoopbackMulticast(std::uint16_t port, bool receive) {
  UdpSettings s;
  s.mode = UdpMode::kMulticast;
  s.destination = "239.255.42.99";
  s.destination_port = port != 0 ? port : kDisDefaultPort;  // a receiver sends nothing
  s.bind_address = "0.0.0.0";
  s.local_port = port;
  s.receive = receive;
  s.multicast_interface = "127.0.0.1";
  s.multicast_ttl = 0;
  s.multicast_loopback = true;
  return s;
}

double Seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int Reap(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(Multicast, ADatagramReachesAnotherProcessOverLoopback) {
  UdpSocket receiver(LoopbackMulticast(0, true));
  const std::uint16_t port = receiver.local_port();
  ASSERT_NE(port, 0);
  const pid_t child = fork();
  if (child == 0) {
    UdpSocket sender(LoopbackMulticast(port, false));
    const std::array<std::uint8_t, 4> message{0xd1, 0x5, 0x0, 0x7};
    for (int i = 0; i < 20; ++i) {
      sender.Send(message.data(), message.size());
      usleep(10000);
    }
    _exit(0);
  }
  std::array<std::uint8_t, 64> buffer{};
  std::ptrdiff_t n = -1;
  for (int i = 0; i < 4000 && n < 0; ++i) {
    n = receiver.Receive(buffer.data(), buffer.size());
    if (n < 0) usleep(500);
  }
  EXPECT_EQ(Reap(child), 0);
  ASSERT_EQ(n, 4) << "no multicast datagram from the other process within 2 s";
  EXPECT_EQ(buffer[0], 0xd1);
  EXPECT_EQ(buffer[3], 0x7);
}

TEST(Multicast, TheInstructorStationHearsAThousandVehicleFleet) {
  constexpr int kVehicles = 1000;
  DisListenerSettings settings;
  settings.udp = LoopbackMulticast(0, true);
  settings.max_entities = kVehicles;
  settings.max_datagrams_per_poll = 4096;
  settings.ghost.timeout = 30.0;  // the publisher may run slower than real time on a loaded host
  DisListener listener(settings);
  const std::uint16_t port = listener.local_port();
  ASSERT_NE(port, 0);
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  const pid_t child = fork();
  if (child == 0) {
    // The Player side: 8 s of the exercise at 30 frames/s, paced no faster than real time.
    close(pipe_fds[0]);
    testing::DisFleetScene scene(kVehicles, LoopbackMulticast(port, false), false);
    const double start = Seconds();
    for (int frame = 0; frame < 240; ++frame) {
      scene.Frame(1.0 / 30);
      const double ahead = scene.time() - (Seconds() - start);
      if (ahead > 0) usleep(useconds_t(ahead * 1e6));
    }
    const std::string sent = std::to_string(scene.publisher().pdus_sent()) + "\n";
    if (write(pipe_fds[1], sent.data(), sent.size()) < 0) _exit(2);
    _exit(0);
  }
  close(pipe_fds[1]);
  // The Ghost side: poll at ~100 Hz until the child is done, then once more.
  int status = -1;
  const double start = Seconds();
  while (Seconds() - start < 120) {
    listener.Poll(Seconds() - start);
    int s = 0;
    if (waitpid(child, &s, WNOHANG) == child) {
      status = WIFEXITED(s) ? WEXITSTATUS(s) : 128 + WTERMSIG(s);
      break;
    }
    usleep(10000);
  }
  listener.Poll(Seconds() - start);
  char text[32] = {};
  const ssize_t got = read(pipe_fds[0], text, sizeof text - 1);
  close(pipe_fds[0]);
  ASSERT_EQ(status, 0) << "the publishing process failed or did not finish in 120 s";
  ASSERT_GT(got, 0);
  const long sent = std::stol(text);

  // Every vehicle is a Ghost, each with its own id, and all of them were heard.
  ASSERT_EQ(int(listener.entities().size()), kVehicles);
  std::set<int> ids;
  for (const RemoteEntity& e : listener.entities()) ids.insert(e.id.entity);
  EXPECT_EQ(int(ids.size()), kVehicles);
  EXPECT_EQ(*ids.begin(), 1);
  EXPECT_EQ(*ids.rbegin(), kVehicles);
  // Dead reckoning keeps the traffic far below one PDU per vehicle per frame (240 frames).
  EXPECT_LT(sent, long(kVehicles) * 240 / 4);
  EXPECT_GE(sent, kVehicles);
  // Most of what was sent arrived (loopback drops only when the receive buffer overflows).
  EXPECT_GT(double(listener.statistics().accepted), 0.9 * double(sent))
      << listener.statistics().accepted << " of " << sent;
  EXPECT_EQ(listener.statistics().over_capacity, 0u);
}

}  // namespace
}  // namespace avalon
