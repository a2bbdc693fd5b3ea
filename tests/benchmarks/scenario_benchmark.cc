// The full docking scenario (approach, landing, seal, transfer, flooding, release, departure)
// without rendering. Target: at least 100 times faster than real time. The counter
// `realtime_factor` is simulated seconds per wall-clock second.
#include <string>

#include <benchmark/benchmark.h>

#include "avalon/scenario/runner.h"
#include "avalon/scenario/scenario.h"

namespace {

void BM_FullDockingScenario(benchmark::State& state) {
  const avalon::Scenario scenario =
      avalon::LoadScenario(AVALON_ASSETS_DIR "/scenarios/release_and_depart.toml");
  double simulated = 0;
  for (auto _ : state) {
    avalon::ScenarioRunner runner(scenario);
    runner.Run();
    simulated += runner.time();
    benchmark::DoNotOptimize(runner.mating().phase());
  }
  state.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["simulated_s"] = scenario.duration;
}
BENCHMARK(BM_FullDockingScenario)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// Issue 12's speed target: the aligned approach at 240 Hz, on the meshes (arg 0; at least 50
// times real time) and on the primitives (arg 1), in one run of this program.
void BM_AlignedApproach(benchmark::State& state) {
  avalon::Scenario scenario =
      avalon::LoadScenario(AVALON_ASSETS_DIR "/scenarios/aligned_approach.toml");
  if (state.range(0) == 1) scenario.collision = avalon::CollisionModel::kPrimitives;
  double simulated = 0;
  for (auto _ : state) {
    avalon::ScenarioRunner runner(scenario);
    runner.Run();
    simulated += runner.time();
    benchmark::DoNotOptimize(runner.mating().phase());
  }
  state.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.SetLabel(state.range(0) == 1 ? "primitives" : "meshes");
}
BENCHMARK(BM_AlignedApproach)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_DockingSubstep(benchmark::State& state) {
  avalon::Scenario scenario =
      avalon::LoadScenario(AVALON_ASSETS_DIR "/scenarios/aligned_approach.toml");
  scenario.duration = 1e6;
  avalon::ScenarioRunner runner(scenario);
  runner.Advance(100.0);  // on the seat, dewatering: contacts and seal active
  for (auto _ : state) runner.Step();
}
BENCHMARK(BM_DockingSubstep)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
