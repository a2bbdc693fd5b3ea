// avalon-sweep as a user runs it: the same table with 1 and 2 workers and under mpirun, a killed
// worker or a killed sweep losing nothing, a resumed sweep simulating each run once, and the
// envelope plot. The sweep is tests/sweep/small_sweep.toml (20 runs of 20 s).
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kSweep = std::string(AVALON_SOURCE_DIR) + "/tests/sweep/small_sweep.toml";

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("avalon_sweep_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Starts a program in its own process group with stdout and stderr to `log`.
pid_t Spawn(const std::vector<std::string>& args, const fs::path& log,
            const std::vector<std::string>& env = {}) {
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    FILE* out = std::fopen(log.c_str(), "w");
    if (out) {
      dup2(fileno(out), 1);
      dup2(fileno(out), 2);
    }
    for (const std::string& e : env) putenv(const_cast<char*>(e.c_str()));
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

int Wait(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Runs avalon-sweep to the end; returns its exit status.
int Sweep(const fs::path& out, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {AVALON_SWEEP_EXE, kSweep, "--out", out.string(), "--no-plot"};
  args.insert(args.end(), extra.begin(), extra.end());
  return Wait(Spawn(args, out / "log.txt"));
}

// Rows of a query on a results database, each row's columns joined by '|'.
std::vector<std::string> Query(const fs::path& db_path, const std::string& sql) {
  sqlite3* db = nullptr;
  std::vector<std::string> rows;
  if (sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    return rows;
  }
  sqlite3_busy_timeout(db, 5000);
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) == SQLITE_OK) {
    while (sqlite3_step(s) == SQLITE_ROW) {
      std::string row;
      for (int c = 0; c < sqlite3_column_count(s); ++c) {
        const unsigned char* text = sqlite3_column_text(s, c);
        row += (c ? "|" : "") + std::string(text ? reinterpret_cast<const char*>(text) : "");
      }
      rows.push_back(row);
    }
  }
  sqlite3_finalize(s);
  sqlite3_close(db);
  return rows;
}

int RowCount(const fs::path& db) {
  const std::vector<std::string> rows = Query(db, "SELECT COUNT(*) FROM results");
  return rows.empty() ? 0 : std::stoi(rows[0]);
}

std::vector<pid_t> Children(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  std::vector<pid_t> children;
  pid_t child;
  while (in >> child) children.push_back(child);
  return children;
}

std::string CommandOf(pid_t pid) {
  std::string text = Read("/proc/" + std::to_string(pid) + "/cmdline");
  return text.substr(0, text.find('\0'));
}

// A run's child under mpirun: an avalon-sweep process whose parent is an avalon-sweep rank.
pid_t RunChildUnder(pid_t root) {
  std::vector<pid_t> queue = {root};
  for (std::size_t i = 0; i < queue.size(); ++i) {
    for (pid_t child : Children(queue[i])) {
      if (i > 0 && CommandOf(child) == AVALON_SWEEP_EXE &&
          CommandOf(queue[i]) == AVALON_SWEEP_EXE) {
        return child;
      }
      queue.push_back(child);
    }
  }
  return -1;
}

int FailedAttempts(const fs::path& db) {
  return int(Query(db, "SELECT run FROM attempts WHERE completed = 0").size());
}

// Kills run children (found by `find`) of the sweep `pid` once a few rows are in, until the
// database records an attempt whose worker died: a child that had just written its row when it
// was killed dies having lost nothing, which is no test. Returns false if the sweep ended first.
template <typename Find>
bool KillAWorkerMidRun(pid_t pid, const fs::path& db, Find find) {
  for (int i = 0; i < 6000; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (FailedAttempts(db) > 0) return true;
    if (RowCount(db) < 3) continue;
    if (waitpid(pid, nullptr, WNOHANG) == pid) return false;
    const pid_t child = find(pid);
    if (child <= 0) continue;
    kill(child, SIGKILL);
    for (int j = 0; j < 200 && FailedAttempts(db) == 0; ++j) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  return FailedAttempts(db) > 0;
}

// The table of the sweep on one worker, computed once per test program.
const std::string& Reference() {
  static const std::string table = [] {
    // One directory per test: ctest runs the tests of this file side by side.
    const fs::path out = FreshDir(std::string("reference_") +
                                  testing::UnitTest::GetInstance()->current_test_info()->name());
    EXPECT_EQ(Sweep(out, {"--workers", "1"}), 0) << Read(out / "log.txt");
    return Read(out / "results.csv");
  }();
  return table;
}

TEST(SweepRun, OneAndTwoWorkersGiveTheSameRows) {
  const std::string& one = Reference();
  // 21 lines: the header and 20 runs, in run order; both outcomes occur (the table is not flat).
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 21);
  EXPECT_NE(one.find(",pass,"), std::string::npos);
  EXPECT_NE(one.find("expected a hard landing"), std::string::npos);
  const fs::path out = FreshDir("two_workers");
  ASSERT_EQ(Sweep(out, {"--workers", "2"}), 0) << Read(out / "log.txt");
  EXPECT_EQ(Read(out / "results.csv"), one);
  EXPECT_NE(Read(out / "summary.txt").find("rows: 20 of 20 runs"), std::string::npos);
}

TEST(SweepRun, MpirunWithThreeRanksGivesTheSameRows) {
#ifndef AVALON_MPIRUN
  GTEST_SKIP() << "avalon-sweep was built without MPI";
#else
  const std::string& one = Reference();
  const fs::path out = FreshDir("mpi");
  const pid_t pid = Spawn({AVALON_MPIRUN, "-np", "3", "--oversubscribe", AVALON_SWEEP_EXE, kSweep,
                           "--out", out.string(), "--no-plot"},
                          out / "log.txt",
                          {"OMPI_ALLOW_RUN_AS_ROOT=1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1",
                           "OMPI_MCA_rmaps_base_oversubscribe=1"});
  ASSERT_EQ(Wait(pid), 0) << Read(out / "log.txt");
  const std::string log = Read(out / "log.txt");
  EXPECT_NE(log.find("on 2 MPI workers"), std::string::npos) << log;
  EXPECT_EQ(Read(out / "results.csv"), one);
#endif
}

TEST(SweepRun, UnderMpirunAKilledWorkerLosesOnlyItsRunWhichIsRetried) {
#ifndef AVALON_MPIRUN
  GTEST_SKIP() << "avalon-sweep was built without MPI";
#else
  const std::string& one = Reference();
  const fs::path out = FreshDir("mpi_killed_worker");
  const pid_t pid =
      Spawn({AVALON_MPIRUN, "-np", "3", "--oversubscribe", AVALON_SWEEP_EXE, kSweep, "--out",
             out.string(), "--no-plot"},
            out / "log.txt", {"OMPI_ALLOW_RUN_AS_ROOT=1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"});
  ASSERT_TRUE(KillAWorkerMidRun(pid, out / "results.db", RunChildUnder)) << Read(out / "log.txt");
  ASSERT_EQ(Wait(pid), 0) << Read(out / "log.txt");
  EXPECT_NE(Read(out / "log.txt").find("killed by signal 9; retrying"), std::string::npos);
  EXPECT_EQ(Read(out / "results.csv"), one);
  // Each death cost one attempt, and each was retried.
  const int failed = FailedAttempts(out / "results.db");
  EXPECT_GE(failed, 1);
  const std::string log = Read(out / "log.txt");
  int retries = 0;
  for (std::size_t at = log.find("; retrying"); at != std::string::npos;
       at = log.find("; retrying", at + 1)) {
    ++retries;
  }
  EXPECT_EQ(retries, failed);
#endif
}

TEST(SweepRun, AKilledWorkerLosesOnlyItsRunWhichIsRetried) {
  const std::string& one = Reference();
  const fs::path out = FreshDir("killed_worker");
  const pid_t pid =
      Spawn({AVALON_SWEEP_EXE, kSweep, "--out", out.string(), "--no-plot", "--workers", "2"},
            out / "log.txt");
  ASSERT_TRUE(KillAWorkerMidRun(pid, out / "results.db", [](pid_t p) {
    const std::vector<pid_t> children = Children(p);
    return children.empty() ? pid_t(-1) : children.front();
  })) << Read(out / "log.txt");
  ASSERT_EQ(Wait(pid), 0) << Read(out / "log.txt");
  EXPECT_NE(Read(out / "log.txt").find("killed by signal 9; retrying"), std::string::npos);
  EXPECT_EQ(Read(out / "results.csv"), one);
  // Each death cost one attempt, and each was retried.
  const int failed = FailedAttempts(out / "results.db");
  EXPECT_GE(failed, 1);
  const std::string log = Read(out / "log.txt");
  int retries = 0;
  for (std::size_t at = log.find("; retrying"); at != std::string::npos;
       at = log.find("; retrying", at + 1)) {
    ++retries;
  }
  EXPECT_EQ(retries, failed);
}

TEST(SweepRun, AResumedSweepSimulatesEachRunOnce) {
  const std::string& one = Reference();
  const fs::path out = FreshDir("resumed");
  // First the first 5 runs; then the whole sweep, killed (with its workers) part way.
  ASSERT_EQ(Sweep(out, {"--workers", "2", "--limit", "5"}), 0) << Read(out / "log.txt");
  EXPECT_EQ(RowCount(out / "results.db"), 5);
  const pid_t pid =
      Spawn({AVALON_SWEEP_EXE, kSweep, "--out", out.string(), "--no-plot", "--workers", "2"},
            out / "log2.txt");
  int rows = 0;
  for (int i = 0; i < 3000 && rows < 11; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    rows = RowCount(out / "results.db");
  }
  kill(-pid, SIGKILL);
  Wait(pid);
  rows = RowCount(out / "results.db");
  ASSERT_GE(rows, 11);
  ASSERT_LT(rows, 20) << "the sweep ended before it was killed: make the test's sweep longer";
  // The rest.
  ASSERT_EQ(Sweep(out, {"--workers", "2"}), 0) << Read(out / "log.txt");
  EXPECT_NE(Read(out / "log.txt").find(std::to_string(rows) + " already in"), std::string::npos)
      << Read(out / "log.txt");
  EXPECT_EQ(Read(out / "results.csv"), one);
  // Every run was completed once: none twice.
  const std::vector<std::string> counts =
      Query(out / "results.db",
            "SELECT run, COUNT(*) FROM attempts WHERE completed = 1 GROUP BY run ORDER BY run");
  ASSERT_EQ(counts.size(), 20u);
  for (int r = 0; r < 20; ++r) EXPECT_EQ(counts[r], std::to_string(r) + "|1");
}

TEST(SweepRun, ADatabaseOfAnotherSweepIsRefused) {
  const fs::path out = FreshDir("other_sweep");
  ASSERT_EQ(Sweep(out, {"--limit", "1"}), 0) << Read(out / "log.txt");
  // Another sweep of the same base, its results sent to the same directory.
  const fs::path other = out / "other.toml";
  std::ofstream(other) << "base = \"" << AVALON_SOURCE_DIR
                       << "/assets/scenarios/hard_landing.toml\"\n"
                          "[[parameter]]\npath = \"dsrv.velocity[2]\"\nvalues = [0.3]\n";
  const int status =
      Wait(Spawn({AVALON_SWEEP_EXE, other.string(), "--out", out.string()}, out / "log_other.txt"));
  EXPECT_EQ(status, 2);
  EXPECT_NE(Read(out / "log_other.txt").find("holds the results of another sweep"),
            std::string::npos)
      << Read(out / "log_other.txt");
  EXPECT_EQ(RowCount(out / "results.db"), 1);
}

TEST(SweepRun, TheEnvelopePlotShowsTheTablesSuccessRegion) {
  if (Wait(Spawn({AVALON_PYTHON3, "-c", "import matplotlib"}, FreshDir("matplotlib") / "log")) !=
      0) {
    GTEST_SKIP() << AVALON_PYTHON3 << " has no matplotlib (Debian: python3-matplotlib)";
  }
  const fs::path out = FreshDir("plot");
  ASSERT_EQ(Wait(Spawn({AVALON_SWEEP_EXE, kSweep, "--out", out.string()}, out / "log.txt")), 0)
      << Read(out / "log.txt");
  ASSERT_TRUE(fs::exists(out / "envelope.png")) << Read(out / "log.txt");
  EXPECT_GT(fs::file_size(out / "envelope.png"), 10000u);
  // Every point's pixel has its class's colour, and its class is the table's.
  const int status =
      Wait(Spawn({AVALON_PYTHON3, std::string(AVALON_SOURCE_DIR) + "/tests/sweep/check_envelope.py",
                  (out / "results.csv").string(), (out / "envelope.png").string(),
                  "dsrv.position_ned[1]", "dsrv.velocity[2]"},
                 out / "check.txt"));
  EXPECT_EQ(status, 0) << Read(out / "check.txt");
  // The success region has as many points as the table has passed runs (one run a point here).
  const std::string passed =
      Query(out / "results.db", "SELECT COUNT(*) FROM results WHERE passed = 1")[0];
  EXPECT_NE(passed, "0");
  EXPECT_NE(Read(out / "check.txt").find("20 points, " + passed + " in the success region"),
            std::string::npos)
      << Read(out / "check.txt");
}

}  // namespace
