// Cost of the DIS path per frame: codec, dead reckoning, the Player's check, a listener's work.
// Run from a Release build: build/tests/dis/avalon_dis_benchmark
#include <array>
#include <vector>

#include <benchmark/benchmark.h>
#include <Eigen/Geometry>

#include "avalon/dis/dead_reckoning.h"
#include "avalon/dis/entity_state_pdu.h"
#include "avalon/dis/listener.h"
#include "avalon/dis/player_ghost.h"

namespace avalon {
namespace {

EntityStatePdu SamplePdu() {
  EntityStatePdu p;
  p.entity_id = {1, 2, 3};
  p.entity_type = kDsrvEntityType;
  p.linear_velocity = {1.5f, -0.25f, 0.125f};
  p.location = {-2707064.123, -4260174.5, 3885327.75};
  p.orientation = {0.5f, -0.125f, 0.0625f};
  p.linear_acceleration = {0.01f, 0.02f, 0.03f};
  p.angular_velocity = {0.001f, 0.002f, 0.003f};
  p.SetMarking("DSRV-1");
  return p;
}

void BM_EncodeEntityState(benchmark::State& state) {
  const EntityStatePdu p = SamplePdu();
  std::array<std::uint8_t, kEntityStatePduSize> out{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(EncodeEntityState(p, out.data(), out.size()));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EncodeEntityState);

void BM_DecodeEntityState(benchmark::State& state) {
  std::array<std::uint8_t, kEntityStatePduSize> bytes{};
  EncodeEntityState(SamplePdu(), bytes.data(), bytes.size());
  EntityStatePdu p;
  for (auto _ : state) {
    benchmark::DoNotOptimize(DecodeEntityState(bytes.data(), bytes.size(), &p));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_DecodeEntityState);

void BM_DeadReckon(benchmark::State& state) {
  DeadReckoningState s = DeadReckoningStateFromPdu(SamplePdu());
  s.algorithm = DeadReckoningAlgorithm(state.range(0));
  double t = 0;
  for (auto _ : state) {
    t += 0.02;
    benchmark::DoNotOptimize(DeadReckon(s, t));
  }
  state.SetLabel(std::string(ToString(s.algorithm)));
}
BENCHMARK(BM_DeadReckon)
    ->Arg(int(DeadReckoningAlgorithm::kRvw))
    ->Arg(int(DeadReckoningAlgorithm::kRvb));

void BM_PlayerCheck(benchmark::State& state) {
  Player player{PlayerSettings()};
  EntityMotion m;
  m.location_E = {6378137.0, 0, 0};
  m.velocity_E = {0, 1, 0};
  player.Sent(0, MakeDeadReckoningState(DeadReckoningAlgorithm::kRvw, m));
  double t = 0;
  for (auto _ : state) {
    t += 1e-6;
    m.location_E.y() = t;
    benchmark::DoNotOptimize(player.Check(t, m));
  }
}
BENCHMARK(BM_PlayerCheck);

// One listener frame with N remote entities: every entity's PDU arrives, then the refresh.
void BM_ListenerFrame(benchmark::State& state) {
  DisListenerSettings settings;
  settings.max_entities = int(state.range(0));
  DisListener listener = DisListener::WithoutSocket(settings);
  std::vector<std::array<std::uint8_t, kEntityStatePduSize>> datagrams(std::size_t(state.range(0)));
  for (std::size_t i = 0; i < datagrams.size(); ++i) {
    EntityStatePdu p = SamplePdu();
    p.entity_id.entity = std::uint16_t(i + 1);
    EncodeEntityState(p, datagrams[i].data(), datagrams[i].size());
  }
  double now = 0;
  for (auto _ : state) {
    now += 0.02;
    for (const auto& d : datagrams) listener.Ingest(d.data(), d.size(), now);
    listener.Refresh(now);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ListenerFrame)->Arg(2)->Arg(100)->Arg(1000);  // 1000: under 33 ms keeps 30 fps

}  // namespace
}  // namespace avalon

BENCHMARK_MAIN();
