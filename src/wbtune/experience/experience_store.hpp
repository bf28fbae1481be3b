#pragma once
// The experience store: one SQLite file that optimisation runs of ONE problem append their trials
// to, and that later runs (and the contextual model) read all earlier trials from. Several
// processes and MPI ranks may write the same file at once.
//
// Guarantees
// - A store holds the trials of one problem, its identity: the scenario hash (the caller's hex
//   digest of the scenario without its context values), the context names and the omega variable
//   names, compared exactly and in order. Opening it with another identity is refused, naming the
//   file and what differs (both hashes, or both name lists). scenario_name is kept for messages
//   only and never compared.
// - Values read back are bit-identical to those written: REAL columns hold IEEE doubles, the JSON
//   arrays are written with round-trip precision (nlohmann::json), seeds are decimal TEXT (SQLite
//   integers are signed 64-bit). The one exception is the sign of a zero in a REAL column (SQLite
//   may store 0.0 as an integer): -0.0 reads back as 0.0, which compares equal.
// - Concurrency: WAL journal mode, a busy timeout (30 s by default) on every connection, each write
//   one `BEGIN IMMEDIATE` transaction (so a trial is all there or not at all), and race-free
//   creation: several processes creating the same new file at once all succeed and agree (tables
//   made with CREATE TABLE IF NOT EXISTS and the meta rows with INSERT OR IGNORE in one IMMEDIATE
//   transaction; every opener then reads the meta back and checks it). One ExperienceStore object
//   is used by one thread at a time.
//
// Schema (format_version 1; query it with `sqlite3 FILE`):
//   meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)
//     rows: format_version ("1"), scenario_hash, scenario_name, context_names and variable_names
//     (JSON arrays of strings), created_utc ("2025-01-31T12:00:00Z").
//   runs(id INTEGER PRIMARY KEY, label TEXT NOT NULL, optimizer TEXT NOT NULL,
//        seed TEXT NOT NULL /*decimal uint64*/, context TEXT NOT NULL /*JSON array of numbers*/,
//        results_dir TEXT NOT NULL, started_utc TEXT NOT NULL)
//   trials(run_id INTEGER NOT NULL REFERENCES runs(id), trial INTEGER NOT NULL,
//          context TEXT NOT NULL, omega TEXT NOT NULL /*JSON arrays of numbers, real units*/,
//          objective REAL NOT NULL, j_t REAL, success INTEGER NOT NULL /*0 or 1*/,
//          fell INTEGER NOT NULL /*0 or 1*/, failure TEXT, goal_error_m REAL,
//          closest_goal_error_m REAL, PRIMARY KEY(run_id, trial))
//   An absent optional value is SQL NULL.
//
// Errors: every message starts "experience store FILE: ".
// - StoreRefused (a wbtune::Error) when the store cannot be used at all: not an SQLite database or
//   damaged (a text file, a truncated database), an SQLite file without our tables, another
//   identity, a format_version newer than 1, a missing meta row, a file that cannot be opened (or
//   is absent for read_only), or locked by another connection beyond the busy timeout (the message
//   says "locked" and gives the timeout; nothing of the refused write is in the store).
// - wbtune::Error for a bad write, naming the field and its value: a context or omega of the wrong
//   size, a non-finite number, a duplicate (run_id, trial), an unknown run_id; and for a value read
//   back that is not what this code writes (a context array of the wrong length, a non-number),
//   naming the table, the row (runs id, or trials run_id and trial) and the column.
#include "wbtune/common/error.hpp"

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace wbtune::experience {

namespace detail {
// Closes a connection (sqlite3_close_v2) for std::unique_ptr.
struct CloseDb {
  void operator()(sqlite3* db) const noexcept;
};
}  // namespace detail

// The store cannot be used: another scenario's, damaged, locked too long, not an SQLite file,
// a newer format.
class StoreRefused : public wbtune::Error {
 public:
  using wbtune::Error::Error;
};

inline constexpr int kStoreFormatVersion = 1;
inline constexpr std::chrono::milliseconds kDefaultBusyTimeout{30'000};

// What a store is for: a store holds the trials of ONE problem; another problem's store is refused.
struct StoreIdentity {
  std::string scenario_hash;                // hex digest of the scenario without its context values (computed by the caller)
  std::string scenario_name;                // for messages only (NOT compared)
  std::vector<std::string> context_names;   // compared, in order
  std::vector<std::string> variable_names;  // omega names, compared, in order
};

// One optimisation run that appends trials.
struct RunInfo {
  std::string label;            // e.g. "weight#3 repeat 0" or the results folder name
  std::string optimizer;        // e.g. "bo/default"
  std::uint64_t seed = 0;       // stored as decimal TEXT, read back exactly
  std::vector<double> context;  // the run's context values (size = context_names)
  std::string results_dir;      // where its own trials.jsonl is (may be empty)
};

struct StoredRun {
  std::int64_t id = 0;
  RunInfo info;
  std::string started_utc;
};

struct StoredTrial {
  std::int64_t run_id = 0;
  int trial = 0;                  // the run's trial number (0 = nominal), >= 0
  std::vector<double> context;    // size = context_names
  std::vector<double> omega;      // real units, size = variable_names
  double objective = 0.0;         // the normalised cost the optimiser saw (finite)
  std::optional<double> j_T;      // raw cost, may be absent
  bool success = false, fell = false;
  std::optional<std::string> failure;  // why it failed, absent when it did not
  std::optional<double> goal_error_m, closest_goal_error_m;
};

enum class OpenMode { read_only, read_write };

class ExperienceStore {
 public:
  // read_write creates the file (and its tables) when absent; read_only requires it to exist.
  // An existing store whose identity differs is refused with a message naming the file and what
  // differs (hash, or which context/variable names, with both lists). `busy_timeout` is how long
  // any call waits for another connection's lock before StoreRefused ("locked").
  static ExperienceStore open(const std::string& path, const StoreIdentity& identity, OpenMode mode,
                              std::chrono::milliseconds busy_timeout = kDefaultBusyTimeout);
  // The identity of an existing store, without checking it (for `inspect`-like tools and messages).
  // Refused as open is for a missing, damaged, foreign or newer-format file.
  static StoreIdentity read_identity(const std::string& path,
                                     std::chrono::milliseconds busy_timeout = kDefaultBusyTimeout);

  ~ExperienceStore();
  ExperienceStore(ExperienceStore&&) noexcept;
  ExperienceStore& operator=(ExperienceStore&&) noexcept;
  ExperienceStore(const ExperienceStore&) = delete;
  ExperienceStore& operator=(const ExperienceStore&) = delete;

  const std::string& path() const { return path_; }
  // The store's own identity (as read_identity gives it: its scenario_name may differ from the caller's).
  const StoreIdentity& identity() const { return identity_; }
  OpenMode mode() const { return mode_; }

  // A new row of runs (started_utc = now); returns its id. Error for a bad context.
  std::int64_t begin_run(const RunInfo& run);
  // One transaction; a duplicate (run_id, trial), an unknown run_id or a bad value is an Error
  // and nothing is written.
  void append(const StoredTrial& trial);
  std::vector<StoredTrial> trials() const;  // all, ordered by run id then trial
  // The store as it was at a moment, for a run that must see the same experience when resumed:
  // a mark (SQLite's rowid of the last trial appended, 0 for none; rowids only grow, as the
  // store never deletes) and the trials appended up to it, ordered as trials().
  std::int64_t last_trial_mark() const;
  std::vector<StoredTrial> trials_up_to(std::int64_t mark) const;
  std::vector<StoredRun> runs() const;      // all, ordered by id
  std::size_t trial_count() const;

 private:
  ExperienceStore(std::string path, StoreIdentity identity, OpenMode mode, std::chrono::milliseconds busy_timeout,
                  std::unique_ptr<sqlite3, detail::CloseDb> db);

  std::string path_;
  StoreIdentity identity_;
  OpenMode mode_ = OpenMode::read_only;
  std::chrono::milliseconds busy_timeout_{kDefaultBusyTimeout};
  std::unique_ptr<sqlite3, detail::CloseDb> db_;
};

}  // namespace wbtune::experience
