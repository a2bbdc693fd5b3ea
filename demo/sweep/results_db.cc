#include "results_db.h"

#include <sqlite3.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace avalon::sweep {
namespace {

std::string Quote(const std::string& identifier) {
  std::string q = "\"";
  for (char c : identifier) {
    q += c;
    if (c == '"') q += '"';
  }
  return q + "\"";
}

constexpr const char* kOutcomeColumns[] = {"passed",       "final_phase",     "category",
                                           "reason",       "landed",          "landing_speed",
                                           "hard_landing", "landing_impulse", "peak_impulse",
                                           "time_to_seal", "min_clearance"};

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) {
    q += c;
    if (c == '"') q += '"';
  }
  return q + "\"";
}

class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& path) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK) {
      throw std::runtime_error(path + ": " + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  sqlite3_stmt* get() const { return stmt_; }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace

ResultsDb::ResultsDb(const std::filesystem::path& path, const Sweep& sweep)
    : path_(path.string()), sweep_(sweep) {
  if (sqlite3_open(path_.c_str(), &db_) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw std::runtime_error(path_ + ": cannot open the results database: " + why);
  }
  sqlite3_busy_timeout(db_, 10000);
  // Write-ahead log: each run's commit is one append, and a killed writer leaves the database
  // consistent (SQLite's journal). synchronous=NORMAL survives a killed process, which is the
  // failure a sweep has to survive; a power cut may lose the last runs, not the database.
  Exec("PRAGMA journal_mode=WAL");
  Exec("PRAGMA synchronous=NORMAL");
  Exec("CREATE TABLE IF NOT EXISTS sweep (key TEXT PRIMARY KEY, value TEXT)");
  std::string columns = "run INTEGER PRIMARY KEY";
  for (const Parameter& p : sweep.parameters) columns += ", " + Quote(p.path) + " REAL";
  columns +=
      ", passed INTEGER, final_phase TEXT, category TEXT, reason TEXT, landed INTEGER, "
      "landing_speed REAL, hard_landing INTEGER, landing_impulse REAL, peak_impulse REAL, "
      "time_to_seal REAL, min_clearance REAL";
  Exec("CREATE TABLE IF NOT EXISTS results (" + columns + ")");
  Exec(
      "CREATE TABLE IF NOT EXISTS attempts (run INTEGER, attempt INTEGER, wall_seconds REAL, "
      "worker TEXT, completed INTEGER)");

  char fingerprint[32];
  std::snprintf(fingerprint, sizeof fingerprint, "%016llx",
                static_cast<unsigned long long>(sweep.fingerprint));
  {
    Statement get(db_, "SELECT value FROM sweep WHERE key = 'fingerprint'", path_);
    if (sqlite3_step(get.get()) == SQLITE_ROW) {
      const std::string stored = reinterpret_cast<const char*>(sqlite3_column_text(get.get(), 0));
      if (stored != fingerprint) {
        throw std::runtime_error(path_ + ": holds the results of another sweep (fingerprint " +
                                 stored + ", this sweep " + fingerprint +
                                 "): remove it or choose another --out");
      }
      return;
    }
  }
  Statement put(db_, "INSERT INTO sweep (key, value) VALUES (?1, ?2)", path_);
  std::string paths;
  for (const Parameter& p : sweep.parameters) paths += (paths.empty() ? "" : "\t") + p.path;
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"fingerprint", fingerprint},
                                   {"name", sweep.name},
                                   {"sweep_file", sweep.source.string()},
                                   {"base", sweep.base_path.string()},
                                   {"parameters", paths}}) {
    sqlite3_reset(put.get());
    sqlite3_bind_text(put.get(), 1, key.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(put.get(), 2, value.c_str(), -1, SQLITE_TRANSIENT);
    if (sqlite3_step(put.get()) != SQLITE_DONE)
      throw std::runtime_error(path_ + ": " + sqlite3_errmsg(db_));
  }
}

ResultsDb::~ResultsDb() { sqlite3_close(db_); }

void ResultsDb::Exec(const std::string& sql) const {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string why = error ? error : "unknown error";
    sqlite3_free(error);
    throw std::runtime_error(path_ + ": " + why);
  }
}

std::set<int> ResultsDb::DoneRuns() const {
  std::set<int> done;
  Statement s(db_, "SELECT run FROM results", path_);
  while (sqlite3_step(s.get()) == SQLITE_ROW) done.insert(sqlite3_column_int(s.get(), 0));
  return done;
}

bool ResultsDb::Write(int run, const Outcome& o) {
  std::string sql = "INSERT OR IGNORE INTO results VALUES (?";
  const int n = int(sweep_.parameters.size()) + 1 + int(std::size(kOutcomeColumns));
  for (int i = 1; i < n; ++i) sql += ", ?";
  sql += ")";
  Statement s(db_, sql, path_);
  int k = 1;
  sqlite3_bind_int(s.get(), k++, run);
  for (double v : sweep_.samples.at(std::size_t(run))) sqlite3_bind_double(s.get(), k++, v);
  sqlite3_bind_int(s.get(), k++, o.passed);
  sqlite3_bind_text(s.get(), k++, o.final_phase.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.get(), k++, o.category.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.get(), k++, o.reason.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int(s.get(), k++, o.landed);
  sqlite3_bind_double(s.get(), k++, o.landing_speed);
  sqlite3_bind_int(s.get(), k++, o.hard_landing);
  sqlite3_bind_double(s.get(), k++, o.landing_impulse);
  sqlite3_bind_double(s.get(), k++, o.peak_impulse);
  if (o.time_to_seal >= 0) {
    sqlite3_bind_double(s.get(), k++, o.time_to_seal);
  } else {
    sqlite3_bind_null(s.get(), k++);
  }
  sqlite3_bind_double(s.get(), k++, o.min_clearance);
  if (sqlite3_step(s.get()) != SQLITE_DONE)
    throw std::runtime_error(path_ + ": " + sqlite3_errmsg(db_));
  return sqlite3_changes(db_) == 1;
}

void ResultsDb::WriteAttempt(int run, int attempt, double wall_seconds, const std::string& worker,
                             bool completed) {
  Statement s(db_, "INSERT INTO attempts VALUES (?1, ?2, ?3, ?4, ?5)", path_);
  sqlite3_bind_int(s.get(), 1, run);
  sqlite3_bind_int(s.get(), 2, attempt);
  sqlite3_bind_double(s.get(), 3, wall_seconds);
  sqlite3_bind_text(s.get(), 4, worker.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int(s.get(), 5, completed);
  if (sqlite3_step(s.get()) != SQLITE_DONE)
    throw std::runtime_error(path_ + ": " + sqlite3_errmsg(db_));
}

void ResultsDb::WriteCsv(std::ostream& out) const {
  out << "run";
  for (const Parameter& p : sweep_.parameters) out << "," << CsvField(p.path);
  for (const char* c : kOutcomeColumns) out << "," << c;
  out << "\n";
  Statement s(db_, "SELECT * FROM results ORDER BY run", path_);
  const int columns = sqlite3_column_count(s.get());
  while (sqlite3_step(s.get()) == SQLITE_ROW) {
    for (int c = 0; c < columns; ++c) {
      if (c > 0) out << ",";
      switch (sqlite3_column_type(s.get(), c)) {
        case SQLITE_INTEGER:
          out << sqlite3_column_int64(s.get(), c);
          break;
        case SQLITE_FLOAT: {
          char text[40];
          std::snprintf(text, sizeof text, "%.17g", sqlite3_column_double(s.get(), c));
          out << text;
          break;
        }
        case SQLITE_TEXT:
          out << CsvField(reinterpret_cast<const char*>(sqlite3_column_text(s.get(), c)));
          break;
        default:
          break;
      }
    }
    out << "\n";
  }
}

}  // namespace avalon::sweep
