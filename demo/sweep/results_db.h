// The results of a sweep in SQLite: one row per run (its parameters and outcome), each committed
// as it arrives so that a killed sweep keeps every finished run, and a resumed one skips them.
//
// Tables: `sweep` (key, value: the sweep's name, fingerprint and parameter paths), `results`
// (run INTEGER PRIMARY KEY, one REAL column per parameter named by its path, then the outcome),
// `attempts` (run, attempt, wall_seconds, worker: how each run went, which varies between sweeps
// of the same file and so is kept out of `results`).
#pragma once

#include <filesystem>
#include <ostream>
#include <set>
#include <string>

#include "outcome.h"
#include "sweep_file.h"

struct sqlite3;

namespace avalon::sweep {

class ResultsDb {
 public:
  /// Opens or creates the database. Throws std::runtime_error naming the file when it cannot be
  /// opened, or when it holds the results of a different sweep (another fingerprint).
  ResultsDb(const std::filesystem::path& path, const Sweep& sweep);
  ~ResultsDb();
  ResultsDb(const ResultsDb&) = delete;
  ResultsDb& operator=(const ResultsDb&) = delete;

  /// Runs already in `results`.
  std::set<int> DoneRuns() const;
  /// Inserts one run's row and commits it. A run already written is left as it is (returns
  /// false). Throws std::runtime_error when SQLite fails.
  bool Write(int run, const Outcome& outcome);
  /// Records one attempt at a run (also the ones whose worker died).
  void WriteAttempt(int run, int attempt, double wall_seconds, const std::string& worker,
                    bool completed);

  /// The results as CSV, ordered by run: header of "run", the parameter paths, then the outcome
  /// columns; numbers with 17 significant digits (they read back to the same double); an empty
  /// field for a time_to_seal never reached.
  void WriteCsv(std::ostream& out) const;

 private:
  void Exec(const std::string& sql) const;
  sqlite3* db_ = nullptr;
  std::string path_;
  const Sweep& sweep_;
};

}  // namespace avalon::sweep
