// Running sweep runs in worker processes. Each run is simulated in its own child process, forked
// from a parent that never simulates: every run starts from the same process state (so its row
// is the same whichever worker ran it, and after whatever other runs), and a worker that crashes
// or is killed takes only its current run with it; the parent retries it.
#pragma once

#include <sys/types.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "outcome.h"
#include "sweep_file.h"

namespace avalon::sweep {

/// What became of one attempt at a run.
struct Attempt {
  int run = 0;
  int attempt = 1;                 ///< 1 for the first try
  std::optional<Outcome> outcome;  ///< nullopt: the worker died (see `death`)
  std::string death;               ///< "killed by signal 9", "exited with status 3"
  double wall_seconds = 0;
};

/// Times a run is tried before its row records that the worker died every time.
constexpr int kMaxAttempts = 3;

/// The outcome a run gets when its worker died kMaxAttempts times (category "worker died").
Outcome DeadWorkerOutcome(const std::string& death);

/// Simulates run `run` in the calling process (what a child does) and returns its outcome line.
/// A scenario the runner refuses (a vehicle file that does not load) gives the category "error".
std::string SimulateRun(const Sweep& sweep, int run);

/// One run in one forked child. Not copyable.
class ChildRun {
 public:
  ChildRun(const Sweep& sweep, int run, int attempt);
  ~ChildRun();
  ChildRun(const ChildRun&) = delete;
  ChildRun& operator=(const ChildRun&) = delete;

  int fd() const { return fd_; }
  pid_t pid() const { return pid_; }
  int run() const { return run_; }
  /// Reads what is available; true when the child has closed its end (then call Finish).
  bool ReadAvailable();
  /// Reaps the child and returns the attempt.
  Attempt Finish();

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
  int run_;
  int attempt_;
  std::string output_;
  double start_;
};

/// Runs `runs` on `workers` concurrent children, retrying a run whose child died up to
/// kMaxAttempts times. `on_attempt` is called in this process for every attempt, in completion
/// order. Throws std::system_error when fork or pipe fails.
void RunLocal(const Sweep& sweep, const std::vector<int>& runs, int workers,
              const std::function<void(const Attempt&)>& on_attempt);

/// Seconds on a monotonic clock.
double Now();

}  // namespace avalon::sweep
