#include "wbtune/experience/experience_store.hpp"

#include "wbtune/common/text.hpp"

#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <map>
#include <thread>
#include <utility>

namespace wbtune::experience {

void detail::CloseDb::operator()(sqlite3* db) const noexcept { sqlite3_close_v2(db); }

namespace {

using nlohmann::json;

// SQL kept verbatim in one place: the header's schema comment describes exactly these.
constexpr const char* kSchema[] = {
    "CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)",
    "CREATE TABLE IF NOT EXISTS runs(id INTEGER PRIMARY KEY, label TEXT NOT NULL, optimizer TEXT NOT NULL, "
    "seed TEXT NOT NULL, context TEXT NOT NULL, results_dir TEXT NOT NULL, started_utc TEXT NOT NULL)",
    "CREATE TABLE IF NOT EXISTS trials(run_id INTEGER NOT NULL REFERENCES runs(id), trial INTEGER NOT NULL, "
    "context TEXT NOT NULL, omega TEXT NOT NULL, objective REAL NOT NULL, j_t REAL, success INTEGER NOT NULL, "
    "fell INTEGER NOT NULL, failure TEXT, goal_error_m REAL, closest_goal_error_m REAL, PRIMARY KEY(run_id, trial))",
};
constexpr const char* kInsertTrial =
    "INSERT INTO trials(run_id, trial, context, omega, objective, j_t, success, fell, failure, goal_error_m, "
    "closest_goal_error_m) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)";
constexpr const char* kSelectTrials =
    "SELECT run_id, trial, context, omega, objective, j_t, success, fell, failure, goal_error_m, "
    "closest_goal_error_m FROM trials ORDER BY run_id, trial";
constexpr const char* kSelectTrialsUpTo =
    "SELECT run_id, trial, context, omega, objective, j_t, success, fell, failure, goal_error_m, "
    "closest_goal_error_m FROM trials WHERE rowid <= ?1 ORDER BY run_id, trial";

std::string store_prefix(const std::string& path) { return "experience store " + path + ": "; }

// A value for a message, cut short so that a damaged cell cannot flood it.
std::string quoted(const std::string& text) {
  constexpr std::size_t kLongest = 80;
  return "'" + (text.size() > kLongest ? text.substr(0, kLongest) + "..." : text) + "'";
}

std::string names_text(const std::vector<std::string>& names) { return json(names).dump(); }

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm parts{};
  gmtime_r(&now, &parts);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &parts);
  return text;
}

// The connection an operation runs on, with what its messages need.
struct Connection {
  sqlite3* db;
  const std::string& path;
  std::chrono::milliseconds busy_timeout;

  // Throws for SQLite's result `rc` of `doing`: StoreRefused when the store itself cannot be used
  // (locked, damaged, not a database, cannot be opened), Error otherwise.
  [[noreturn]] void fail(int rc, const std::string& doing) const {
    const std::string reason = db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    const std::string head = store_prefix(path);
    switch (rc & 0xff) {
      case SQLITE_BUSY:
      case SQLITE_LOCKED:
        throw StoreRefused(head + "is locked by another connection for longer than the busy timeout of " +
                           std::to_string(busy_timeout.count()) + " ms (while " + doing + ")");
      case SQLITE_NOTADB:
      case SQLITE_CORRUPT:
        throw StoreRefused(head + "is not an SQLite database or is damaged (" + reason + ", while " + doing + ")");
      case SQLITE_CANTOPEN: {
        const int system = db != nullptr ? sqlite3_system_errno(db) : 0;
        throw StoreRefused(head + "cannot be opened (" + reason + (system != 0 ? std::string(": ") + std::strerror(system) : "") + ")");
      }
      default:
        throw Error(head + doing + " failed: " + reason);
    }
  }
};

// A prepared statement (sqlite3_prepare_v2, values bound, never spliced into the SQL).
class Statement {
 public:
  Statement(const Connection& c, const char* sql, std::string doing) : c_(c), doing_(std::move(doing)) {
    const int rc = sqlite3_prepare_v2(c.db, sql, -1, &stmt_, nullptr);
    if (rc != SQLITE_OK) c.fail(rc, doing_);
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void bind_text(int index, const std::string& text) {
    check(sqlite3_bind_text(stmt_, index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT));
  }
  void bind_real(int index, double value) { check(sqlite3_bind_double(stmt_, index, value)); }
  void bind_int(int index, std::int64_t value) { check(sqlite3_bind_int64(stmt_, index, value)); }
  void bind_real(int index, const std::optional<double>& value) {
    value ? bind_real(index, *value) : check(sqlite3_bind_null(stmt_, index));
  }
  void bind_text(int index, const std::optional<std::string>& text) {
    text ? bind_text(index, *text) : check(sqlite3_bind_null(stmt_, index));
  }
  // SQLite's result of one step, for callers that tell constraint violations apart.
  int try_step() { return sqlite3_step(stmt_); }
  // True while there is a row, false when done; throws for anything else.
  bool step() {
    const int rc = try_step();
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) c_.fail(rc, doing_);
    return false;
  }
  void run() {
    while (step()) {
    }
  }
  sqlite3_stmt* get() const { return stmt_; }

 private:
  void check(int rc) const {
    if (rc != SQLITE_OK) c_.fail(rc, doing_);
  }

  const Connection& c_;
  std::string doing_;
  sqlite3_stmt* stmt_ = nullptr;
};

// BEGIN IMMEDIATE ... COMMIT: the write lock is taken up front (waiting up to the busy timeout),
// so a write never fails half-way for a lock; anything not committed is rolled back.
class WriteTransaction {
 public:
  explicit WriteTransaction(const Connection& c) : c_(c) { Statement(c, "BEGIN IMMEDIATE", "starting a write transaction").run(); }
  ~WriteTransaction() {
    if (!committed_ && sqlite3_get_autocommit(c_.db) == 0) sqlite3_exec(c_.db, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  WriteTransaction(const WriteTransaction&) = delete;
  WriteTransaction& operator=(const WriteTransaction&) = delete;
  void commit() {
    Statement(c_, "COMMIT", "committing a write transaction").run();
    committed_ = true;
  }

 private:
  const Connection& c_;
  bool committed_ = false;
};

std::vector<std::string> table_names(const Connection& c) {
  Statement s(c, "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite\\_%' ESCAPE '\\' ORDER BY name",
              "listing the tables");
  std::vector<std::string> names;
  while (s.step()) {
    const unsigned char* name = sqlite3_column_text(s.get(), 0);
    names.emplace_back(name != nullptr ? reinterpret_cast<const char*>(name) : "");
  }
  return names;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The tables and meta rows of a new store, in one IMMEDIATE transaction: of several processes
// creating it at once, the first creates and the others find its meta (and check it after).
void create_store(const Connection& c, const StoreIdentity& identity) {
  WriteTransaction write(c);
  const std::vector<std::string> tables = table_names(c);
  if (!contains(tables, "meta")) {
    if (!tables.empty())
      throw StoreRefused(store_prefix(c.path) + "is an SQLite database of something else (tables " + joined(tables) +
                         ", no table meta), not an experience store");
    for (const char* sql : kSchema) Statement(c, sql, "creating the tables").run();
    const std::pair<const char*, std::string> rows[] = {
        {"format_version", std::to_string(kStoreFormatVersion)},
        {"scenario_hash", identity.scenario_hash},
        {"scenario_name", identity.scenario_name},
        {"context_names", names_text(identity.context_names)},
        {"variable_names", names_text(identity.variable_names)},
        {"created_utc", utc_now()},
    };
    for (const auto& [key, value] : rows) {
      Statement insert(c, "INSERT OR IGNORE INTO meta(key, value) VALUES (?1, ?2)", "writing table meta");
      insert.bind_text(1, std::string(key));
      insert.bind_text(2, value);
      insert.run();
    }
  }
  write.commit();
}

std::map<std::string, std::string> meta_rows(const Connection& c) {
  Statement s(c, "SELECT key, value FROM meta", "reading table meta");
  std::map<std::string, std::string> rows;
  while (s.step()) {
    const unsigned char* key = sqlite3_column_text(s.get(), 0);
    const unsigned char* value = sqlite3_column_text(s.get(), 1);
    if (key == nullptr) continue;
    rows[reinterpret_cast<const char*>(key)] = value != nullptr ? reinterpret_cast<const char*>(value) : "";
  }
  return rows;
}

void check_format_version(const std::string& head, const std::string& text) {
  int version = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), version);
  if (ec != std::errc() || end != text.data() + text.size())
    throw StoreRefused(head + "table meta, format_version " + quoted(text) + " is not a whole number");
  if (version > kStoreFormatVersion)
    throw StoreRefused(head + "format_version " + text + " is newer than this wbtune reads (" +
                       std::to_string(kStoreFormatVersion) + "); use a newer wbtune");
  if (version < 1) throw StoreRefused(head + "format_version " + text + " is not a format wbtune ever wrote");
}

std::vector<std::string> names_from_meta(const std::string& head, const std::string& key, const std::string& text) {
  const json parsed = json::parse(text, nullptr, false);
  std::vector<std::string> names;
  bool good = parsed.is_array();
  for (const auto& item : good ? parsed : json::array()) {
    if (!item.is_string()) good = false;
    else names.push_back(item.get<std::string>());
  }
  if (!good) throw StoreRefused(head + "table meta, " + key + " " + quoted(text) + " is not a JSON array of names");
  return names;
}

// The identity in meta, after the format and the tables are checked: refused for anything but
// a whole format-1 store.
StoreIdentity stored_identity(const Connection& c) {
  const std::string head = store_prefix(c.path);
  const std::vector<std::string> tables = table_names(c);
  if (!contains(tables, "meta"))
    throw StoreRefused(head + "is not an experience store: it has no table meta" +
                       (tables.empty() ? std::string(" (it is empty)") : " (its tables: " + joined(tables) + ")"));
  const std::map<std::string, std::string> meta = meta_rows(c);
  const auto row = [&](const std::string& key) -> const std::string& {
    const auto found = meta.find(key);
    if (found == meta.end()) throw StoreRefused(head + "table meta has no row " + key + ": the store is damaged");
    return found->second;
  };
  check_format_version(head, row("format_version"));
  for (const char* table : {"runs", "trials"})
    if (!contains(tables, table)) throw StoreRefused(head + "has no table " + table + ": the store is damaged");
  StoreIdentity identity;
  identity.scenario_hash = row("scenario_hash");
  identity.scenario_name = row("scenario_name");
  identity.context_names = names_from_meta(head, "context_names", row("context_names"));
  identity.variable_names = names_from_meta(head, "variable_names", row("variable_names"));
  row("created_utc");
  return identity;
}

void check_same_problem(const std::string& path, const StoreIdentity& stored, const StoreIdentity& wanted) {
  std::vector<std::string> differences;
  if (stored.scenario_hash != wanted.scenario_hash)
    differences.push_back("its scenario hash " + stored.scenario_hash + " (scenario '" + stored.scenario_name +
                          "') is not this scenario's " + wanted.scenario_hash + " (scenario '" + wanted.scenario_name + "')");
  if (stored.context_names != wanted.context_names)
    differences.push_back("its context names " + names_text(stored.context_names) + " are not this scenario's " +
                          names_text(wanted.context_names));
  if (stored.variable_names != wanted.variable_names)
    differences.push_back("its variable names " + names_text(stored.variable_names) + " are not this scenario's " +
                          names_text(wanted.variable_names));
  if (!differences.empty())
    throw StoreRefused(store_prefix(path) + "holds the trials of another problem: " + joined(differences, std::string_view("; ")));
}

// PRAGMA journal_mode = WAL, retried until the busy timeout: switching a new file to WAL needs
// its exclusive lock, and SQLite reports SQLITE_BUSY for it at once, without the busy handler,
// while another process that opened the same new file at the same instant holds a lock on it.
void switch_to_wal(const Connection& c) {
  const auto deadline = std::chrono::steady_clock::now() + c.busy_timeout;
  for (;;) {
    Statement pragma(c, "PRAGMA journal_mode = WAL", "switching to WAL journal mode");
    const int rc = pragma.try_step();
    if (rc == SQLITE_ROW || rc == SQLITE_DONE) return;
    if ((rc & 0xff) != SQLITE_BUSY || std::chrono::steady_clock::now() >= deadline) c.fail(rc, "switching to WAL journal mode");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::unique_ptr<sqlite3, detail::CloseDb> connect(const std::string& path, OpenMode mode, std::chrono::milliseconds busy_timeout) {
  const std::string head = store_prefix(path);
  if (busy_timeout.count() < 0) throw Error(head + "busy timeout " + std::to_string(busy_timeout.count()) + " ms is negative");
  std::error_code ec;
  if (mode == OpenMode::read_only && !std::filesystem::exists(path, ec))
    throw StoreRefused(head + "does not exist (a store opened read_only must exist)");
  sqlite3* raw = nullptr;
  const int flags = mode == OpenMode::read_only ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  const int rc = sqlite3_open_v2(path.c_str(), &raw, flags, nullptr);
  std::unique_ptr<sqlite3, detail::CloseDb> db(raw);
  const Connection c{db.get(), path, busy_timeout};
  if (rc != SQLITE_OK) c.fail(rc, "opening the file");
  sqlite3_extended_result_codes(raw, 1);
  sqlite3_busy_timeout(raw, static_cast<int>(std::min<std::chrono::milliseconds::rep>(busy_timeout.count(), INT_MAX)));
  Statement(c, "PRAGMA foreign_keys = ON", "enabling foreign keys").run();
  // WAL lets readers go on while one process writes; it is kept in the file, so read_only
  // connections get it too. Where WAL cannot be had (a file system without shared memory) the
  // rollback journal still serialises writers correctly, only with readers waiting.
  if (mode == OpenMode::read_write) switch_to_wal(c);
  return db;
}

void check_values(const std::string& head, const std::string& field, const std::vector<double>& values,
                  const std::vector<std::string>& names, const char* kind) {
  if (values.size() != names.size())
    throw Error(head + field + " has " + std::to_string(values.size()) + " values but the store has " +
                std::to_string(names.size()) + " " + kind + " names " + names_text(names));
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw Error(head + field + "[" + std::to_string(i) + "] (" + names[i] + ") is " + number_text(values[i]) + ": must be finite");
}

void check_finite(const std::string& head, const std::string& field, const std::optional<double>& value) {
  if (value && !std::isfinite(*value)) throw Error(head + field + " is " + number_text(*value) + ": must be finite");
}

// The cells of one row read back, each checked to be what this code writes; a mismatch names
// the table, the row and the column.
class Row {
 public:
  Row(sqlite3_stmt* stmt, std::string where) : stmt_(stmt), where_(std::move(where)) {}
  void set_where(std::string where) { where_ = std::move(where); }

  std::int64_t integer(int col, const char* name) const {
    if (sqlite3_column_type(stmt_, col) != SQLITE_INTEGER) bad(col, name, "expected an integer");
    return sqlite3_column_int64(stmt_, col);
  }
  double real(int col, const char* name) const {
    const int type = sqlite3_column_type(stmt_, col);
    const double value = sqlite3_column_double(stmt_, col);
    if ((type != SQLITE_FLOAT && type != SQLITE_INTEGER) || !std::isfinite(value)) bad(col, name, "expected a finite number");
    return value;
  }
  std::optional<double> optional_real(int col, const char* name) const {
    if (sqlite3_column_type(stmt_, col) == SQLITE_NULL) return std::nullopt;
    return real(col, name);
  }
  std::string text(int col, const char* name) const {
    if (sqlite3_column_type(stmt_, col) != SQLITE_TEXT) bad(col, name, "expected text");
    return raw_text(col);
  }
  std::optional<std::string> optional_text(int col, const char* name) const {
    if (sqlite3_column_type(stmt_, col) == SQLITE_NULL) return std::nullopt;
    return text(col, name);
  }
  bool flag(int col, const char* name) const {
    const std::int64_t value = integer(col, name);
    if (value != 0 && value != 1) bad(col, name, "expected 0 or 1");
    return value == 1;
  }
  std::vector<double> numbers(int col, const char* name, std::size_t size) const;
  std::uint64_t seed(int col, const char* name) const;
  [[noreturn]] void bad(int col, const char* name, const std::string& expected) const {
    const int type = sqlite3_column_type(stmt_, col);
    const std::string found = type == SQLITE_NULL ? "NULL" : type == SQLITE_BLOB ? "a blob" : quoted(raw_text(col));
    throw Error(where_ + ", column " + name + ": " + expected + ", found " + found);
  }

 private:
  std::string raw_text(int col) const {
    const unsigned char* text = sqlite3_column_text(stmt_, col);
    return text != nullptr ? std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, col))) : "";
  }

  sqlite3_stmt* stmt_;
  std::string where_;
};

std::vector<double> Row::numbers(int col, const char* name, std::size_t size) const {
  const std::string expected = "expected a JSON array of " + std::to_string(size) + " finite numbers";
  const json parsed = json::parse(text(col, name), nullptr, false);
  if (!parsed.is_array() || parsed.size() != size) bad(col, name, expected);
  std::vector<double> values;
  values.reserve(size);
  for (const auto& item : parsed) {
    if (!item.is_number() || !std::isfinite(item.get<double>())) bad(col, name, expected);
    values.push_back(item.get<double>());
  }
  return values;
}

std::uint64_t Row::seed(int col, const char* name) const {
  const std::string digits = text(col, name);
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size()) bad(col, name, "expected a decimal unsigned 64-bit seed");
  return value;
}

StoredTrial trial_from_row(sqlite3_stmt* stmt, const std::string& head, const StoreIdentity& identity) {
  Row row(stmt, head + "table trials, a row");
  StoredTrial t;
  t.run_id = row.integer(0, "run_id");
  const std::int64_t trial = row.integer(1, "trial");
  row.set_where(head + "table trials, row (run_id " + std::to_string(t.run_id) + ", trial " + std::to_string(trial) + ")");
  if (trial < 0 || trial > INT_MAX) row.bad(1, "trial", "expected a trial number from 0 to " + std::to_string(INT_MAX));
  t.trial = static_cast<int>(trial);
  t.context = row.numbers(2, "context", identity.context_names.size());
  t.omega = row.numbers(3, "omega", identity.variable_names.size());
  t.objective = row.real(4, "objective");
  t.j_T = row.optional_real(5, "j_t");
  t.success = row.flag(6, "success");
  t.fell = row.flag(7, "fell");
  t.failure = row.optional_text(8, "failure");
  t.goal_error_m = row.optional_real(9, "goal_error_m");
  t.closest_goal_error_m = row.optional_real(10, "closest_goal_error_m");
  return t;
}

}  // namespace

ExperienceStore::ExperienceStore(std::string path, StoreIdentity identity, OpenMode mode, std::chrono::milliseconds busy_timeout,
                                 std::unique_ptr<sqlite3, detail::CloseDb> db)
    : path_(std::move(path)), identity_(std::move(identity)), mode_(mode), busy_timeout_(busy_timeout), db_(std::move(db)) {}

ExperienceStore::~ExperienceStore() = default;
ExperienceStore::ExperienceStore(ExperienceStore&&) noexcept = default;
ExperienceStore& ExperienceStore::operator=(ExperienceStore&&) noexcept = default;

ExperienceStore ExperienceStore::open(const std::string& path, const StoreIdentity& identity, OpenMode mode,
                                      std::chrono::milliseconds busy_timeout) {
  if (identity.scenario_hash.empty()) throw Error(store_prefix(path) + "the scenario hash to open it with is empty");
  auto db = connect(path, mode, busy_timeout);
  const Connection c{db.get(), path, busy_timeout};
  // Only a store without meta needs the write lock; opening an existing one is a read.
  if (mode == OpenMode::read_write && !contains(table_names(c), "meta")) create_store(c, identity);
  StoreIdentity stored = stored_identity(c);
  check_same_problem(path, stored, identity);
  return ExperienceStore(path, std::move(stored), mode, busy_timeout, std::move(db));
}

StoreIdentity ExperienceStore::read_identity(const std::string& path, std::chrono::milliseconds busy_timeout) {
  const auto db = connect(path, OpenMode::read_only, busy_timeout);
  return stored_identity(Connection{db.get(), path, busy_timeout});
}

namespace {
Connection connection_of(sqlite3* db, const std::string& path, std::chrono::milliseconds busy_timeout) {
  if (db == nullptr) throw Error(store_prefix(path) + "used after being moved from");
  return Connection{db, path, busy_timeout};
}
void require_writable(OpenMode mode, const std::string& path, const char* call) {
  if (mode != OpenMode::read_write) throw Error(store_prefix(path) + "was opened read_only; " + call + " needs read_write");
}
}  // namespace

std::int64_t ExperienceStore::begin_run(const RunInfo& run) {
  const Connection c = connection_of(db_.get(), path_, busy_timeout_);
  require_writable(mode_, path_, "begin_run");
  const std::string head = store_prefix(path_);
  check_values(head, "run '" + run.label + "' context", run.context, identity_.context_names, "context");
  WriteTransaction write(c);
  Statement insert(c, "INSERT INTO runs(label, optimizer, seed, context, results_dir, started_utc) VALUES (?1, ?2, ?3, ?4, ?5, ?6)",
                   "adding run '" + run.label + "' to table runs");
  insert.bind_text(1, run.label);
  insert.bind_text(2, run.optimizer);
  insert.bind_text(3, std::to_string(run.seed));
  insert.bind_text(4, json(run.context).dump());
  insert.bind_text(5, run.results_dir);
  insert.bind_text(6, utc_now());
  insert.run();
  const std::int64_t id = sqlite3_last_insert_rowid(c.db);
  write.commit();
  return id;
}

void ExperienceStore::append(const StoredTrial& t) {
  const Connection c = connection_of(db_.get(), path_, busy_timeout_);
  require_writable(mode_, path_, "append");
  const std::string row = "run_id " + std::to_string(t.run_id) + " trial " + std::to_string(t.trial);
  const std::string head = store_prefix(path_) + "trial (" + row + "): ";
  if (t.trial < 0) throw Error(head + "trial number " + std::to_string(t.trial) + " is negative");
  check_values(head, "context", t.context, identity_.context_names, "context");
  check_values(head, "omega", t.omega, identity_.variable_names, "variable");
  for (const auto& [field, value] : {std::pair{"objective", std::optional(t.objective)}, std::pair{"j_T", t.j_T},
                                     std::pair{"goal_error_m", t.goal_error_m}, std::pair{"closest_goal_error_m", t.closest_goal_error_m}})
    check_finite(head, field, value);
  WriteTransaction write(c);
  Statement insert(c, kInsertTrial, "appending trial (" + row + ") to table trials");
  insert.bind_int(1, t.run_id);
  insert.bind_int(2, t.trial);
  insert.bind_text(3, json(t.context).dump());
  insert.bind_text(4, json(t.omega).dump());
  insert.bind_real(5, t.objective);
  insert.bind_real(6, t.j_T);
  insert.bind_int(7, t.success ? 1 : 0);
  insert.bind_int(8, t.fell ? 1 : 0);
  insert.bind_text(9, t.failure);
  insert.bind_real(10, t.goal_error_m);
  insert.bind_real(11, t.closest_goal_error_m);
  const int rc = insert.try_step();
  if (rc == SQLITE_CONSTRAINT_PRIMARYKEY) throw Error(head + "table trials already holds it (a trial is appended once)");
  if (rc == SQLITE_CONSTRAINT_FOREIGNKEY) throw Error(head + "table runs has no run with id " + std::to_string(t.run_id) + " (begin_run gives the ids)");
  if (rc != SQLITE_DONE) c.fail(rc, "appending trial (" + row + ") to table trials");
  write.commit();
}

std::vector<StoredTrial> ExperienceStore::trials() const {
  const Connection c = connection_of(db_.get(), path_, busy_timeout_);
  const std::string head = store_prefix(path_);
  Statement select(c, kSelectTrials, "reading table trials");
  std::vector<StoredTrial> out;
  while (select.step()) out.push_back(trial_from_row(select.get(), head, identity_));
  return out;
}

std::vector<StoredRun> ExperienceStore::runs() const {
  const Connection c = connection_of(db_.get(), path_, busy_timeout_);
  const std::string head = store_prefix(path_);
  Statement select(c, "SELECT id, label, optimizer, seed, context, results_dir, started_utc FROM runs ORDER BY id", "reading table runs");
  std::vector<StoredRun> out;
  while (select.step()) {
    Row row(select.get(), head + "table runs, a row");
    StoredRun run;
    run.id = row.integer(0, "id");
    row.set_where(head + "table runs, row (id " + std::to_string(run.id) + ")");
    run.info.label = row.text(1, "label");
    run.info.optimizer = row.text(2, "optimizer");
    run.info.seed = row.seed(3, "seed");
    run.info.context = row.numbers(4, "context", identity_.context_names.size());
    run.info.results_dir = row.text(5, "results_dir");
    run.started_utc = row.text(6, "started_utc");
    out.push_back(std::move(run));
  }
  return out;
}

std::int64_t ExperienceStore::last_trial_mark() const {
  const Connection c = connection_of(db_.get(), path_, busy_timeout_);
  Statement select(c, "SELECT coalesce(max(rowid), 0) FROM trials", "reading table trials");
  select.step();
  return sqlite3_column_int64(select.get(), 0);
}

std::vector<StoredTrial> ExperienceStore::trials_up_to(std::int64_t mark) const {
  const Connection c = connection_of(db_.get(), path_, busy_timeout_);
  const std::string head = store_prefix(path_);
  Statement select(c, kSelectTrialsUpTo, "reading table trials");
  select.bind_int(1, mark);
  std::vector<StoredTrial> out;
  while (select.step()) out.push_back(trial_from_row(select.get(), head, identity_));
  return out;
}

std::size_t ExperienceStore::trial_count() const {
  const Connection c = connection_of(db_.get(), path_, busy_timeout_);
  Statement count(c, "SELECT count(*) FROM trials", "counting table trials");
  count.step();
  return static_cast<std::size_t>(sqlite3_column_int64(count.get(), 0));
}

}  // namespace wbtune::experience
