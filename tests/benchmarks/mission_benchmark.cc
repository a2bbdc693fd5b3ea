// The rescue mission (assets/scenarios/rescue_mission.toml: three trips, 72 rescued, about 1.5 h
// simulated) without rendering. Issue 14's target: at least 100 times faster than real time.
// `realtime_factor` is simulated seconds per CPU second of the run (Google Benchmark divides a
// rate counter by the CPU time), so a loaded machine does not inflate the wall time into it.
#include <benchmark/benchmark.h>

#include "avalon/scenario/mission.h"
#include "avalon/scenario/scenario.h"

namespace {

void BM_RescueMission(benchmark::State& state) {
  const avalon::Scenario scenario =
      avalon::LoadScenario(AVALON_ASSETS_DIR "/scenarios/rescue_mission.toml");
  double simulated = 0;
  int rescued = 0;
  for (auto _ : state) {
    avalon::MissionRunner mission(scenario);
    mission.Run();
    simulated += mission.time();
    rescued = mission.rescued();
    benchmark::DoNotOptimize(rescued);
  }
  state.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["simulated_s"] = simulated / double(state.iterations());
  state.counters["rescued"] = rescued;
}
BENCHMARK(BM_RescueMission)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
