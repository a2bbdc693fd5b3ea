// What a flood of 100,000 PDUs per second costs a listener's frame (docs/dis.md, "Network
// faults"). At 60 frames per second that is 1,667 datagrams per frame.
//   BM_PollUnderFlood/<limit>: one Poll on a loopback socket into which a frame's worth of
//     datagrams was sent; the counters say how many datagrams the Poll worked off (the kernel's
//     receive buffer drops what does not fit) and how often it stopped at the limit.
//   BM_IngestFrame/<datagrams>: the listener's own work for that many datagrams, no socket:
//     the frame cost that max_datagrams_per_poll bounds.
#include <cstdint>
#include <vector>

#include <benchmark/benchmark.h>

#include "avalon/dis/entity_state_pdu.h"
#include "avalon/dis/listener.h"
#include "avalon/dis/udp_transport.h"

namespace avalon {
namespace {

constexpr int kPerFrame = 100000 / 60;

// Hostile traffic: valid PDUs of many entities, more of them than the listener keeps.
std::vector<std::vector<std::uint8_t>> Flood(const LocalTangentFrame& frame, int count) {
  std::vector<std::vector<std::uint8_t>> out;
  for (int i = 0; i < count; ++i) {
    EntityStatePdu pdu;
    pdu.entity_id = {1, 9, std::uint16_t(1 + i % 1000)};
    pdu.location = frame.EcefFromNed(Vector3(i % 1000, 0, 30));
    pdu.timestamp = DisTimestamp(0.001 * i, false);
    std::vector<std::uint8_t> bytes(pdu.WireSize());
    EncodeEntityState(pdu, bytes.data(), bytes.size());
    out.push_back(std::move(bytes));
  }
  return out;
}

DisListenerSettings Settings(int limit) {
  DisListenerSettings s;
  s.origin = {36.6, -121.9, 0};
  s.udp.mode = UdpMode::kUnicast;
  s.udp.bind_address = "127.0.0.1";
  s.udp.local_port = 0;
  s.max_datagrams_per_poll = limit;
  return s;
}

void BM_PollUnderFlood(benchmark::State& state) {
  DisListener listener(Settings(int(state.range(0))));
  UdpSettings tx;
  tx.mode = UdpMode::kUnicast;
  tx.destination = "127.0.0.1";
  tx.destination_port = listener.local_port();
  tx.receive = false;
  UdpSocket sender(tx);
  const auto flood = Flood(listener.frame(), kPerFrame);
  double now = 0;
  std::uint64_t mark = 0, worked = 0, hits = 0, hit_mark = 0;
  for (auto _ : state) {
    state.PauseTiming();
    worked += listener.statistics().datagrams - mark;  // by the last timed Poll
    hits += listener.statistics().poll_limit_hits - hit_mark;
    for (int i = 0; i < 64; ++i) listener.Poll(now);  // drain what is left, untimed
    for (const auto& d : flood) sender.Send(d.data(), d.size());
    now += 1.0 / 60;
    mark = listener.statistics().datagrams;
    hit_mark = listener.statistics().poll_limit_hits;
    state.ResumeTiming();
    listener.Poll(now);
  }
  worked += listener.statistics().datagrams - mark;
  hits += listener.statistics().poll_limit_hits - hit_mark;
  state.counters["datagrams_per_poll"] = double(worked) / double(state.iterations());
  state.counters["polls_at_limit"] = double(hits) / double(state.iterations());
}
BENCHMARK(BM_PollUnderFlood)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMicrosecond);

void BM_IngestFrame(benchmark::State& state) {
  DisListener listener = DisListener::WithoutSocket(Settings(1024));
  const auto flood = Flood(listener.frame(), int(state.range(0)));
  double now = 0;
  for (auto _ : state) {
    for (const auto& d : flood) listener.Ingest(d.data(), d.size(), now);
    listener.Refresh(now);
    now += 1.0 / 60;
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_IngestFrame)
    ->Arg(64)
    ->Arg(256)
    ->Arg(1024)
    ->Arg(kPerFrame)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace avalon

BENCHMARK_MAIN();
