// avalon-dis: a small DIS 7 peer for trying the network without the demo.
//   avalon-dis send   [--destination A] [--port P] ...  publishes a DSRV circling at depth
//   avalon-dis listen [--bind A] [--port P] ...         prints the entities it hears, once a second
#include <chrono>
#include <csignal>
#include <cstdio>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>
#include <Eigen/Geometry>

#include "avalon/dis/listener.h"
#include "avalon/dis/publisher.h"
#include "avalon/error.h"

namespace {

volatile std::sig_atomic_t stop_requested = 0;
void OnSignal(int) { stop_requested = 1; }

constexpr double kPi = 3.14159265358979323846;

struct Common {
  std::string mode = "broadcast";
  std::string address;
  std::uint16_t port = avalon::kDisDefaultPort;
  int exercise = 1;
  double latitude = 36.6;
  double longitude = -121.9;
  double duration = 0;  // 0: until interrupted
};

avalon::UdpMode ModeOf(const std::string& mode) {
  if (mode == "unicast") return avalon::UdpMode::kUnicast;
  if (mode == "multicast") return avalon::UdpMode::kMulticast;
  return avalon::UdpMode::kBroadcast;
}

const char* ReasonName(avalon::UpdateReason reason) {
  switch (reason) {
    case avalon::UpdateReason::kFirst:
      return "first";
    case avalon::UpdateReason::kPosition:
      return "position threshold";
    case avalon::UpdateReason::kOrientation:
      return "orientation threshold";
    case avalon::UpdateReason::kHeartbeat:
      return "heartbeat";
    case avalon::UpdateReason::kForced:
      return "forced";
    case avalon::UpdateReason::kNone:
      break;
  }
  return "none";
}

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int Send(const Common& c, const std::string& marking, int site, int application, int entity,
         double speed, double radius, double depth, double rate) {
  avalon::DisPublisherSettings ps;
  ps.exercise_id = std::uint8_t(c.exercise);
  ps.origin = {c.latitude, c.longitude, 0};
  ps.udp.mode = ModeOf(c.mode);
  if (!c.address.empty()) ps.udp.destination = c.address;
  ps.udp.destination_port = c.port;
  avalon::DisPublisher publisher(ps);
  avalon::DisEntitySettings es;
  es.id = {std::uint16_t(site), std::uint16_t(application), std::uint16_t(entity)};
  es.marking = marking;
  const int handle = publisher.AddEntity(es);

  // A circle of the given radius at constant speed and depth, turning to starboard.
  const double r = speed / radius;
  const auto start = std::chrono::steady_clock::now();
  const auto period = std::chrono::duration<double>(1.0 / rate);
  auto next = start;
  double t = 0;
  while (!stop_requested && (c.duration <= 0 || t < c.duration)) {
    t = Seconds(start);
    avalon::VehicleState s;
    s.time = t;
    const double yaw = r * t;
    s.position_ned = {radius * std::sin(yaw), radius * (1 - std::cos(yaw)), depth};
    s.R_NS = Eigen::AngleAxisd(yaw, avalon::Vector3::UnitZ()).toRotationMatrix();
    s.nu << speed, 0, 0, 0, 0, r;
    const avalon::UpdateReason reason = publisher.Publish(handle, s);
    if (reason != avalon::UpdateReason::kNone) {
      std::printf("t=%7.2f s  sent (%s)  n=%8.2f e=%8.2f d=%6.2f\n", t, ReasonName(reason),
                  s.position_ned.x(), s.position_ned.y(), s.position_ned.z());
      std::fflush(stdout);
    }
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  publisher.Deactivate(handle, t);
  std::printf("sent %llu PDUs, %llu send failures\n",
              static_cast<unsigned long long>(publisher.pdus_sent()),
              static_cast<unsigned long long>(publisher.send_failures()));
  return 0;
}

int Listen(const Common& c) {
  avalon::DisListenerSettings ls;
  ls.exercise_id = std::uint8_t(c.exercise);
  ls.origin = {c.latitude, c.longitude, 0};
  ls.udp.mode = ModeOf(c.mode);
  if (!c.address.empty()) ls.udp.bind_address = c.address;
  if (ls.udp.mode == avalon::UdpMode::kMulticast) ls.udp.destination = c.address;
  ls.udp.local_port = c.port;
  avalon::DisListener listener(ls);
  const auto start = std::chrono::steady_clock::now();
  double last_print = -1;
  while (!stop_requested) {
    const double now = Seconds(start);
    if (c.duration > 0 && now >= c.duration) break;
    listener.Poll(now);
    if (now - last_print >= 1.0) {
      last_print = now;
      std::printf("t=%7.2f s  %zu entities\n", now, listener.entities().size());
      for (const avalon::RemoteEntity& e : listener.entities()) {
        std::printf("  %u:%u:%u %-11s %u.%u.%u.%u.%u  n=%9.2f e=%9.2f d=%7.2f  heading %6.1f deg\n",
                    e.id.site, e.id.application, e.id.entity, e.marking.data(), e.type.kind,
                    e.type.domain, e.type.country, e.type.category, e.type.subcategory,
                    e.position_ned.x(), e.position_ned.y(), e.position_ned.z(),
                    e.attitude.yaw * 180 / kPi);
      }
      std::fflush(stdout);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const auto& s = listener.statistics();
  std::printf(
      "datagrams %llu, accepted %llu, malformed %llu, implausible %llu, other exercise %llu\n",
      static_cast<unsigned long long>(s.datagrams), static_cast<unsigned long long>(s.accepted),
      static_cast<unsigned long long>(s.malformed), static_cast<unsigned long long>(s.implausible),
      static_cast<unsigned long long>(s.other_exercise));
  return 0;
}

void AddCommon(CLI::App* app, Common* c) {
  app->add_option("--mode", c->mode, "unicast, broadcast or multicast")
      ->check(CLI::IsMember({"unicast", "broadcast", "multicast"}));
  app->add_option("--port", c->port, "UDP port")->check(CLI::Range(1, 65535));
  app->add_option("--exercise", c->exercise, "DIS exercise ID")->check(CLI::Range(1, 255));
  app->add_option("--lat", c->latitude, "latitude of the scene origin [deg]")
      ->check(CLI::Range(-90.0, 90.0));
  app->add_option("--lon", c->longitude, "longitude of the scene origin [deg]")
      ->check(CLI::Range(-180.0, 180.0));
  app->add_option("--duration", c->duration, "seconds to run (0: until Ctrl-C)")
      ->check(CLI::Range(0.0, 1e7));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"A DIS 7 peer: send a scripted entity, or listen and print entities"};
  app.require_subcommand(1);
  Common send_common, listen_common;
  std::string marking = "DSRV-1";
  int site = 1, application = 99, entity = 1;
  double speed = 1.5, radius = 50, depth = 30, rate = 50;
  CLI::App* send = app.add_subcommand("send", "publish a DSRV circling at depth");
  AddCommon(send, &send_common);
  send->add_option("--destination", send_common.address,
                   "host, broadcast address or multicast group (default 255.255.255.255)");
  send->add_option("--marking", marking, "entity marking, at most 11 ASCII characters");
  send->add_option("--site", site, "entity ID: site")->check(CLI::Range(1, 65534));
  send->add_option("--application", application, "entity ID: application")
      ->check(CLI::Range(1, 65534));
  send->add_option("--entity", entity, "entity ID: entity")->check(CLI::Range(1, 65534));
  send->add_option("--speed", speed, "speed [m/s]")->check(CLI::Range(0.0, 50.0));
  send->add_option("--radius", radius, "turning radius [m]")->check(CLI::Range(1.0, 1e5));
  send->add_option("--depth", depth, "depth [m]")->check(CLI::Range(0.0, 1e4));
  send->add_option("--rate", rate, "frames per second")->check(CLI::Range(1.0, 1000.0));
  CLI::App* listen = app.add_subcommand("listen", "print the entities heard, once a second");
  AddCommon(listen, &listen_common);
  listen->add_option("--bind", listen_common.address,
                     "local address (default 0.0.0.0), or the multicast group to join");
  CLI11_PARSE(app, argc, argv);

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  try {
    if (send->parsed()) {
      return Send(send_common, marking, site, application, entity, speed, radius, depth, rate);
    }
    return Listen(listen_common);
  } catch (const avalon::ConfigError& e) {
    std::fprintf(stderr, "avalon-dis: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "avalon-dis: %s\n", e.what());
  }
  return 1;
}
