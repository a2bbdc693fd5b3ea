// DIS at a thousand entities: a fleet of 1,000 REMUS 100s (one HydrodynamicsFleet) published
// over multicast, with the IEEE 1278.1 Player thresholds (dead reckoning: 1 m, 3°, 5 s heartbeat)
// against a PDU every frame. One iteration is one 30 frames/s frame: step the fleet, publish.
// Counters: PDUs per entity per second of exercise, and the bandwidth [kbit/s] of the Entity
// State PDUs (144 bytes) with their UDP and IPv4 headers (28 bytes).
// Run from a Release build: build/tests/dis/avalon_dis_fleet_benchmark
#include <benchmark/benchmark.h>

#include "fleet_scene.h"

namespace avalon {
namespace {

constexpr double kFrame = 1.0 / 30;

void BM_FleetPublish(benchmark::State& state) {
  UdpSettings udp;
  udp.mode = UdpMode::kMulticast;
  udp.destination = "239.255.42.98";
  udp.destination_port = 3998;
  udp.receive = false;
  udp.multicast_interface = "127.0.0.1";
  udp.multicast_ttl = 0;
  udp.multicast_loopback = false;
  const bool every_frame = state.range(1) != 0;
  testing::DisFleetScene scene(int(state.range(0)), udp, every_frame);
  for (auto _ : state) scene.Frame(kFrame);
  const double sent = double(scene.publisher().pdus_sent());
  state.counters["pdu_per_entity_s"] = sent / (scene.vehicles() * scene.time());
  state.counters["kbit_per_s"] = sent * (144 + 28) * 8 / scene.time() / 1000;
  state.counters["send_failures"] = double(scene.publisher().send_failures());
  state.SetLabel(every_frame ? "every frame" : "dead reckoning (1 m, 3 deg, 5 s)");
}
// 450 frames: 15 s of exercise, three heartbeats.
BENCHMARK(BM_FleetPublish)
    ->Args({1000, 0})
    ->Args({1000, 1})
    ->Iterations(450)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace avalon

BENCHMARK_MAIN();
