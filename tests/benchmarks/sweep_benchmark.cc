// Sweep throughput against the number of workers: avalon-sweep on tests/sweep/small_sweep.toml
// (20 runs of the 20 s hard-landing scenario) with 1, 2, ... worker processes, as a user runs it
// (fork per run, SQLite commit per run, CSV export; no plot). Reports runs per minute; on an idle
// machine with 2 cores, 2 workers should give >= 1.8x the runs/min of 1.
#include <sys/wait.h>
#include <unistd.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace {

void BM_SweepWorkers(benchmark::State& state) {
  const std::string workers = std::to_string(state.range(0));
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("avalon_sweep_benchmark_" + workers);
  const std::string sweep = std::string(AVALON_SOURCE_DIR) + "/tests/sweep/small_sweep.toml";
  int runs = 0;
  double seconds = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(out);
    state.ResumeTiming();
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
      std::vector<std::string> args = {AVALON_SWEEP_EXE, sweep,        "--workers", workers,
                                       "--out",          out.string(), "--no-plot"};
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      if (std::freopen("/dev/null", "w", stdout) == nullptr) _exit(126);
      execv(argv[0], argv.data());
      _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      state.SkipWithError("avalon-sweep failed");
      return;
    }
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    runs += 20;
  }
  // A plain value, not a kIsRate counter: Google Benchmark would print a rate as ".../s".
  state.counters["runs_per_min"] = seconds > 0 ? 60.0 * runs / seconds : 0.0;
}
BENCHMARK(BM_SweepWorkers)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
