// avalon-sweep: runs every run of a sweep file (docs/docking.md, "Sweeps") on the local cores or,
// under mpirun or srun, on every rank, and keeps the results.
//
//   avalon-sweep assets/sweeps/cross_current.toml --workers 2 --out sweep-out
//
// Writes DIR/results.db (SQLite, one row per run, committed as each run ends), DIR/results.csv,
// DIR/summary.txt and, when python3 with matplotlib is there, DIR/envelope.png. Running the same
// command again resumes: runs already in the database are skipped.
//
// Exit status: 0 when every run was simulated (whatever its outcome), 2 for bad input (a
// malformed sweep or scenario file, a database of another sweep, an unwritable output).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "avalon/error.h"
#include "results_db.h"
#include "sweep_file.h"
#include "worker.h"
#ifdef AVALON_SWEEP_MPI
#include "mpi_driver.h"
#endif

namespace {

using avalon::sweep::Attempt;
using avalon::sweep::Outcome;

// A progress bar with the ETA and the failures so far, redrawn in place on a terminal; elsewhere
// (a log file, a batch job) one plain line at every 10 %.
class Progress {
 public:
  Progress(int total, int already_done, bool terminal)
      : total_(total),
        done_(already_done),
        start_done_(already_done),
        terminal_(terminal),
        start_(avalon::sweep::Now()) {}

  void Add(bool failed) {
    ++done_;
    failures_ += failed ? 1 : 0;
    const int tenth = total_ > 0 ? 10 * done_ / total_ : 10;
    if (terminal_) {
      std::fprintf(stdout, "\r%s", Line().c_str());
      if (done_ == total_) std::fprintf(stdout, "\n");
      std::fflush(stdout);
    } else if (tenth != last_tenth_) {
      last_tenth_ = tenth;
      std::fprintf(stdout, "%s\n", Line().c_str());
      std::fflush(stdout);
    }
  }
  void Retry(int run, const std::string& death) {
    if (terminal_) std::fprintf(stdout, "\n");
    std::fprintf(stdout, "avalon-sweep: run %d: worker %s; retrying\n", run, death.c_str());
    std::fflush(stdout);
  }
  int failures() const { return failures_; }
  double elapsed() const { return avalon::sweep::Now() - start_; }
  int simulated() const { return done_ - start_done_; }

 private:
  std::string Line() const {
    const int width = 30;
    const int filled = total_ > 0 ? width * done_ / total_ : width;
    const double t = elapsed();
    const int fresh = done_ - start_done_;
    char eta[32] = "ETA --";
    if (fresh > 0 && done_ < total_) {
      std::snprintf(eta, sizeof eta, "ETA %.0f s", t / fresh * (total_ - done_));
    } else if (done_ == total_) {
      std::snprintf(eta, sizeof eta, "%.0f s", t);
    }
    char text[160];
    std::snprintf(text, sizeof text, "[%s%s] %3d%%  %d/%d runs  %d failed  %s",
                  std::string(std::size_t(filled), '#').c_str(),
                  std::string(std::size_t(width - filled), ' ').c_str(),
                  total_ > 0 ? 100 * done_ / total_ : 100, done_, total_, failures_, eta);
    return text;
  }
  int total_;
  int done_;
  int start_done_;
  int failures_ = 0;
  int last_tenth_ = -1;
  bool terminal_;
  double start_;
};

// What the results hold, by category, for summary.txt and the terminal.
std::string Summary(const avalon::sweep::Sweep& sweep, const std::filesystem::path& csv_path,
                    int simulated, double seconds, int workers, const std::string& mode) {
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);
  std::map<std::string, int> categories;
  int rows = 0, passed = 0;
  // The category is the 3rd outcome column: run, the parameters, passed, final_phase, category.
  const std::size_t passed_column = 1 + sweep.parameters.size();
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        fields.push_back(field);
        field.clear();
      } else {
        field += c;
      }
    }
    fields.push_back(field);
    if (fields.size() <= passed_column + 2) continue;
    ++rows;
    passed += fields[passed_column] == "1" ? 1 : 0;
    ++categories[fields[passed_column + 2]];
  }
  std::ostringstream out;
  out << "sweep: " << sweep.name << " (" << sweep.source.string() << ")\n";
  out << "base scenario: " << sweep.base_path.string() << "\n";
  out << "parameters:";
  for (const auto& p : sweep.parameters) out << " " << p.path;
  out << "\n";
  out << "rows: " << rows << " of " << sweep.runs << " runs; passed " << passed << ", failed "
      << rows - passed << "\n";
  for (const auto& [category, count] : categories) out << "  " << category << ": " << count << "\n";
  char rate[160];
  std::snprintf(rate, sizeof rate,
                "this invocation: %d runs in %.1f s on %d %s workers (%.1f runs/min)\n", simulated,
                seconds, workers, mode.c_str(), seconds > 0 ? 60.0 * simulated / seconds : 0.0);
  out << rate;
  return out.str();
}

int Plot(const avalon::sweep::Sweep& sweep, const std::filesystem::path& out_dir) {
  const char* script_env = std::getenv("AVALON_SWEEP_PLOT_SCRIPT");
  const std::string script = script_env ? script_env : AVALON_SWEEP_PLOT_SCRIPT;
  if (sweep.parameters.size() < 2 && sweep.plot_x.empty()) return 0;
  const std::string x = !sweep.plot_x.empty() ? sweep.plot_x : sweep.parameters[0].path;
  const std::string y = !sweep.plot_y.empty() ? sweep.plot_y
                        : sweep.parameters[0].path == x && sweep.parameters.size() > 1
                            ? sweep.parameters[1].path
                            : sweep.parameters[0].path;
  auto quote = [](const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  const char* python_env = std::getenv("AVALON_PYTHON3");
  const std::string python = python_env ? python_env : AVALON_PYTHON3;
  const std::string command = quote(python) + " " + quote(script) + " " +
                              quote((out_dir / "results.csv").string()) + " --x " + quote(x) +
                              " --y " + quote(y) + " --title " + quote(sweep.name) + " --out " +
                              quote((out_dir / "envelope.png").string());
  return std::system(command.c_str());
}

}  // namespace

int main(int argc, char** argv) {
#ifdef AVALON_SWEEP_MPI
  std::unique_ptr<avalon::sweep::MpiSession> mpi;
  if (avalon::sweep::LaunchedByMpi())
    mpi = std::make_unique<avalon::sweep::MpiSession>(&argc, &argv);
  const int rank = mpi ? mpi->rank() : 0;
#else
  const int rank = 0;
#endif
  CLI::App app{
      "avalon-sweep: run a sweep of a docking scenario (a grid, Latin hypercube or Monte Carlo "
      "sample of some of its fields; see docs/docking.md) on every local core, or on every rank "
      "under mpirun or srun. Keeps one row per run in DIR/results.db (SQLite, committed per run: "
      "running the command again resumes), and writes DIR/results.csv, DIR/summary.txt and the "
      "envelope plot DIR/envelope.png."};
  std::string sweep_path;
  int workers = int(std::max(1u, std::thread::hardware_concurrency()));
  int limit = -1;
  std::string out = "sweep-output";
  bool no_plot = false;
  app.add_option("sweep", sweep_path, "sweep file (.toml)")->required();
  app.add_option("-w,--workers", workers, "worker processes (default: every core; local only)")
      ->check(CLI::Range(1, 4096));
  app.add_option("-l,--limit", limit, "run only the first K runs")->check(CLI::NonNegativeNumber);
  app.add_option("-o,--out", out, "output directory");
  app.add_flag("--no-plot", no_plot, "do not write the envelope plot");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  std::optional<avalon::sweep::Sweep> sweep;
  std::unique_ptr<avalon::sweep::ResultsDb> db;
  const std::filesystem::path out_dir(out);
  std::vector<int> pending;
  int total = 0, already = 0;
  bool ok = true;
  try {
    sweep = avalon::sweep::LoadSweep(sweep_path);
    if (rank == 0) {
      std::filesystem::create_directories(out_dir);
      db = std::make_unique<avalon::sweep::ResultsDb>(out_dir / "results.db", *sweep);
      total = limit >= 0 ? std::min(limit, sweep->runs) : sweep->runs;
      const std::set<int> done = db->DoneRuns();
      for (int r = 0; r < total; ++r) {
        if (done.count(r)) {
          ++already;
        } else {
          pending.push_back(r);
        }
      }
    }
  } catch (const avalon::ConfigError& e) {
    std::cerr << "avalon-sweep: " << e.what() << "\n";
    ok = false;
  } catch (const std::exception& e) {
    std::cerr << "avalon-sweep: " << e.what() << "\n";
    ok = false;
  }
#ifdef AVALON_SWEEP_MPI
  if (mpi) ok = mpi->AllAgree(ok);
#endif
  if (!ok) return 2;
#ifdef AVALON_SWEEP_MPI
  if (mpi && mpi->size() > 1 && rank > 0) {
    mpi->Serve(*sweep);
    return 0;
  }
#endif

  std::string mode = "local";
  int worker_count = workers;
#ifdef AVALON_SWEEP_MPI
  if (mpi && mpi->size() > 1) {
    mode = "MPI";
    worker_count = mpi->size() - 1;
  }
#endif
  std::printf("avalon-sweep: %s: %d runs, %d already in %s, %d to run on %d %s worker%s\n",
              sweep->name.c_str(), total, already, (out_dir / "results.db").string().c_str(),
              int(pending.size()), worker_count, mode.c_str(), worker_count == 1 ? "" : "s");
  std::fflush(stdout);
  Progress progress(total, already, isatty(STDOUT_FILENO) == 1);
  try {
    auto on_attempt = [&](const Attempt& a) {
      db->WriteAttempt(a.run, a.attempt, a.wall_seconds, mode, a.outcome.has_value());
      if (!a.outcome && a.attempt < avalon::sweep::kMaxAttempts) {
        progress.Retry(a.run, a.death);
        return;
      }
      const Outcome o = a.outcome ? *a.outcome : avalon::sweep::DeadWorkerOutcome(a.death);
      db->Write(a.run, o);
      progress.Add(!o.passed);
    };
#ifdef AVALON_SWEEP_MPI
    if (mode == "MPI") {
      mpi->Dispatch(pending, on_attempt);
    } else {
      avalon::sweep::RunLocal(*sweep, pending, workers, on_attempt);
    }
#else
    avalon::sweep::RunLocal(*sweep, pending, workers, on_attempt);
#endif
    const std::filesystem::path csv_path = out_dir / "results.csv";
    {
      std::ofstream csv(csv_path, std::ios::binary);
      db->WriteCsv(csv);
      csv.flush();
      if (!csv) throw std::runtime_error("cannot write " + csv_path.string());
    }
    const std::string summary =
        Summary(*sweep, csv_path, progress.simulated(), progress.elapsed(), worker_count, mode);
    std::ofstream(out_dir / "summary.txt") << summary;
    std::cout << summary;
    if (!no_plot && Plot(*sweep, out_dir) != 0) {
      std::cerr << "avalon-sweep: the envelope plot was not written (python3 with matplotlib?)\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "avalon-sweep: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
