// experience::ExperienceStore (experience/experience_store.hpp): values read back bit-identical
// (seeds up to 2^64-1), another problem's store refused naming what differs, damaged, foreign
// and newer-format files refused without a crash, four processes creating and filling one new
// store at once, a locked store refused after the busy timeout with nothing half-written, and
// bad writes refused naming the field.
#include "../common/expect_error.hpp"
#include "wbtune/experience/experience_store.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>

namespace wbtune::experience {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// A fresh folder under the system's temporary folder, removed with its contents at the end.
class TempFolder {
 public:
  TempFolder() {
    std::string name = (fs::temp_directory_path() / "wbtune-experience-XXXXXX").string();
    if (mkdtemp(name.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = name;
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

StoreIdentity walking() {
  return {"a1b2c3d4", "walk", {"payload_kg", "floor_friction"}, {"step_length", "step_height", "com_height"}};
}

RunInfo run_info(const std::string& label, std::uint64_t seed) { return {label, "bo/default", seed, {1.5, 0.8}, "/results/" + label}; }

StoredTrial plain_trial(std::int64_t run_id, int k) {
  StoredTrial t;
  t.run_id = run_id;
  t.trial = k;
  t.context = {1.5, 0.8};
  t.omega = {0.1 * k, 0.05 + k, -1.0 / (k + 3.0)};
  t.objective = 1.0 / (k + 7.0);
  t.success = k % 2 == 0;
  t.fell = !t.success;
  if (!t.success) t.failure = "fell at " + std::to_string(k) + " s";
  return t;
}

// Runs SQL on a connection of the test's own (to tamper with a store or to hold its lock).
class RawConnection {
 public:
  explicit RawConnection(const std::string& path) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK)
      throw std::runtime_error("cannot open " + path);
    sqlite3_busy_timeout(db_, 10'000);
  }
  ~RawConnection() { sqlite3_close_v2(db_); }
  RawConnection(const RawConnection&) = delete;
  RawConnection& operator=(const RawConnection&) = delete;
  void run(const std::string& sql) {
    char* message = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
      const std::string text = message != nullptr ? message : "?";
      sqlite3_free(message);
      throw std::runtime_error(sql + ": " + text);
    }
  }
  std::string text_of(const std::string& sql) {
    sqlite3_stmt* stmt = nullptr;
    sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr);
    std::string out;
    if (stmt != nullptr && sqlite3_step(stmt) == SQLITE_ROW && sqlite3_column_text(stmt, 0) != nullptr)
      out = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
    sqlite3_finalize(stmt);
    return out;
  }

 private:
  sqlite3* db_ = nullptr;
};

// Asserts that `call` throws StoreRefused (not merely an Error) whose message has every fragment.
template <typename Call>
void expect_refused(Call&& call, std::initializer_list<std::string> fragments) {
  try {
    call();
  } catch (const StoreRefused& refused) {
    const std::string message = refused.what();
    for (const auto& fragment : fragments)
      EXPECT_NE(message.find(fragment), std::string::npos) << "message \"" << message << "\" lacks \"" << fragment << "\"";
    return;
  } catch (const Error& error) {
    ADD_FAILURE() << "expected StoreRefused, got a plain Error: " << error.what();
    return;
  }
  ADD_FAILURE() << "expected StoreRefused";
}

void expect_same_trial(const StoredTrial& got, const StoredTrial& want) {
  EXPECT_EQ(got.run_id, want.run_id);
  EXPECT_EQ(got.trial, want.trial);
  EXPECT_EQ(got.context, want.context);  // vector<double> ==: every element exactly equal
  EXPECT_EQ(got.omega, want.omega);
  EXPECT_EQ(got.objective, want.objective);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(got.objective), std::bit_cast<std::uint64_t>(want.objective));
  EXPECT_EQ(got.j_T, want.j_T);
  EXPECT_EQ(got.success, want.success);
  EXPECT_EQ(got.fell, want.fell);
  EXPECT_EQ(got.failure, want.failure);
  EXPECT_EQ(got.goal_error_m, want.goal_error_m);
  EXPECT_EQ(got.closest_goal_error_m, want.closest_goal_error_m);
}

TEST(ExperienceStore, RoundTripIsBitExact) {
  const TempFolder folder;
  const std::string path = folder.file("store.sqlite");
  const double tricky = 0.1 + 0.2;  // 0.30000000000000004: lost by any printing short of 17 digits
  constexpr std::uint64_t kMaxSeed = std::numeric_limits<std::uint64_t>::max();
  std::vector<StoredTrial> expected;
  {
    ExperienceStore store = ExperienceStore::open(path, walking(), OpenMode::read_write);
    RunInfo first{"weight#3 repeat 0", "bo/default", kMaxSeed, {tricky, 1e-300}, "/results/a"};
    RunInfo second{"weight#4 repeat 1", "cmaes", 0, {-2.5, 1e300}, ""};
    const std::int64_t a = store.begin_run(first);
    const std::int64_t b = store.begin_run(second);
    EXPECT_NE(a, b);
    StoredTrial full{a, 0, {tricky, 1e-300}, {std::nextafter(1.0, 2.0), -1.0 / 3.0, 123456789.123456789}, 1e-300, tricky,
                     true, false, std::nullopt, 5e-324, std::numeric_limits<double>::denorm_min() * 3};
    StoredTrial bare{a, 1, {tricky, 1e-300}, {0.0, -0.0, 1e308}, tricky, std::nullopt, false, true, "QP infeasible at t=1.25 s",
                     std::nullopt, std::nullopt};
    StoredTrial later{b, 7, {-2.5, 1e300}, {std::numbers::e, 2.0, -7.25e-17}, -3.5, -1e-10, false, false, "timeout", 0.125, 0.0625};
    StoredTrial nominal{b, 0, {-2.5, 1e300}, {1.0, 2.0, 3.0}, 42.0, 42.0, true, false, std::nullopt, std::nullopt, 0.5};
    for (const StoredTrial* t : {&later, &bare, &full, &nominal}) store.append(*t);  // out of order on purpose
    expected = {full, bare, nominal, later};
    EXPECT_EQ(store.trial_count(), 4u);
  }
  ExperienceStore store = ExperienceStore::open(path, walking(), OpenMode::read_only);
  const std::vector<StoredTrial> got = store.trials();
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    SCOPED_TRACE("trial " + std::to_string(i));
    expect_same_trial(got[i], expected[i]);
  }
  const std::vector<StoredRun> runs = store.runs();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].info.seed, kMaxSeed);
  EXPECT_EQ(runs[0].info.label, "weight#3 repeat 0");
  EXPECT_EQ(runs[0].info.context, (std::vector<double>{tricky, 1e-300}));
  EXPECT_EQ(runs[0].info.results_dir, "/results/a");
  EXPECT_EQ(runs[1].info.seed, 0u);
  EXPECT_EQ(runs[1].info.optimizer, "cmaes");
  EXPECT_EQ(runs[1].info.results_dir, "");
  EXPECT_EQ(runs[1].info.context, (std::vector<double>{-2.5, 1e300}));
  EXPECT_LT(runs[0].id, runs[1].id);
  ASSERT_EQ(runs[0].started_utc.size(), 20u) << runs[0].started_utc;  // 2025-01-31T12:00:00Z
  EXPECT_EQ(runs[0].started_utc.back(), 'Z');
  EXPECT_EQ(runs[0].started_utc[10], 'T');
  EXPECT_EQ(store.identity().context_names, walking().context_names);
  EXPECT_EQ(store.identity().variable_names, walking().variable_names);
  expect_error_mentioning([&] { store.begin_run(run_info("x", 1)); }, {path, "read_only"});
  EXPECT_EQ(ExperienceStore::read_identity(path).scenario_hash, "a1b2c3d4");
  RawConnection raw(path);
  EXPECT_EQ(raw.text_of("PRAGMA journal_mode"), "wal");
  EXPECT_EQ(raw.text_of("SELECT seed FROM runs ORDER BY id LIMIT 1"), "18446744073709551615");
}

TEST(ExperienceStore, AnotherProblemsStoreIsRefusedNamingWhatDiffers) {
  const TempFolder folder;
  const std::string path = folder.file("store.sqlite");
  ExperienceStore::open(path, walking(), OpenMode::read_write);
  StoreIdentity other_hash = walking();
  other_hash.scenario_hash = "ffff0000";
  other_hash.scenario_name = "stairs";
  for (const OpenMode mode : {OpenMode::read_write, OpenMode::read_only})
    expect_refused([&] { ExperienceStore::open(path, other_hash, mode); }, {path, "a1b2c3d4", "ffff0000", "walk", "stairs"});
  StoreIdentity other_context = walking();
  other_context.context_names = {"payload_kg", "slope_deg"};
  expect_refused([&] { ExperienceStore::open(path, other_context, OpenMode::read_write); },
                 {path, "context names", R"(["payload_kg","floor_friction"])", R"(["payload_kg","slope_deg"])"});
  StoreIdentity reordered = walking();
  std::swap(reordered.variable_names[0], reordered.variable_names[2]);
  expect_refused([&] { ExperienceStore::open(path, reordered, OpenMode::read_only); },
                 {path, "variable names", R"(["step_length","step_height","com_height"])", R"(["com_height","step_height","step_length"])"});
  StoreIdentity fewer = walking();
  fewer.variable_names.pop_back();
  expect_refused([&] { ExperienceStore::open(path, fewer, OpenMode::read_write); }, {"variable names"});
  // Only the name differs: the same problem, accepted; the store keeps its own name.
  StoreIdentity renamed = walking();
  renamed.scenario_name = "walk (copy)";
  ExperienceStore store = ExperienceStore::open(path, renamed, OpenMode::read_write);
  EXPECT_EQ(store.identity().scenario_name, "walk");
  const StoreIdentity stored = ExperienceStore::read_identity(path);
  EXPECT_EQ(stored.scenario_hash, "a1b2c3d4");
  EXPECT_EQ(stored.scenario_name, "walk");
  EXPECT_EQ(stored.context_names, walking().context_names);
  EXPECT_EQ(stored.variable_names, walking().variable_names);
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ExperienceStore, TextForeignAndMissingFilesAreRefusedAndLeftAlone) {
  const TempFolder folder;
  const std::string text = folder.file("notes.sqlite");
  const std::string words = "trial,objective\n0,1.5\n1,0.25\nnot a database, just text that happens to be here\n";
  std::ofstream(text) << words;
  for (const OpenMode mode : {OpenMode::read_write, OpenMode::read_only})
    expect_refused([&] { ExperienceStore::open(text, walking(), mode); }, {text, "not an SQLite database or is damaged"});
  expect_refused([&] { ExperienceStore::read_identity(text); }, {text});
  EXPECT_EQ(file_text(text), words);

  const std::string foreign = folder.file("people.sqlite");
  RawConnection(foreign).run("CREATE TABLE people(name TEXT); INSERT INTO people VALUES ('ada');");
  expect_refused([&] { ExperienceStore::open(foreign, walking(), OpenMode::read_write); }, {foreign, "people", "not an experience store"});
  expect_refused([&] { ExperienceStore::open(foreign, walking(), OpenMode::read_only); }, {foreign, "people", "no table meta"});
  EXPECT_EQ(RawConnection(foreign).text_of("SELECT count(*) FROM sqlite_master"), "1");  // no table of ours added

  const std::string empty = folder.file("empty.sqlite");
  std::ofstream{empty};
  expect_refused([&] { ExperienceStore::open(empty, walking(), OpenMode::read_only); }, {empty, "no table meta"});

  const std::string missing = folder.file("missing.sqlite");
  expect_refused([&] { ExperienceStore::open(missing, walking(), OpenMode::read_only); }, {missing, "does not exist"});
  expect_refused([&] { ExperienceStore::read_identity(missing); }, {missing});
  EXPECT_FALSE(fs::exists(missing));
  const std::string nowhere = folder.file("no-such-folder/store.sqlite");
  expect_refused([&] { ExperienceStore::open(nowhere, walking(), OpenMode::read_write); }, {nowhere, "cannot be opened"});
}

// Everything a damaged store can be asked; each either answers or throws wbtune::Error.
void read_everything_or_refuse(const std::string& path, OpenMode mode, std::size_t written) {
  try {
    ExperienceStore store = ExperienceStore::open(path, walking(), mode);
    const std::size_t count = store.trial_count();
    const std::vector<StoredTrial> trials = store.trials();
    EXPECT_EQ(trials.size(), count);
    EXPECT_LE(count, written);
    for (const StoredTrial& t : trials) {
      EXPECT_EQ(t.context.size(), 2u);
      EXPECT_EQ(t.omega.size(), 3u);
      EXPECT_TRUE(std::isfinite(t.objective));
    }
    store.runs();
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
}

TEST(ExperienceStore, TruncatedStoreIsRefusedOrReadsCleanlyNeverACrash) {
  const TempFolder folder;
  const std::string path = folder.file("store.sqlite");
  constexpr int kTrials = 600;
  {
    ExperienceStore store = ExperienceStore::open(path, walking(), OpenMode::read_write);
    const std::int64_t run = store.begin_run(run_info("long run", 7));
    for (int k = 0; k < kTrials; ++k) store.append(plain_trial(run, k));
  }
  ASSERT_FALSE(fs::exists(path + "-wal"));  // the last connection checkpointed: all in the file
  const auto size = fs::file_size(path);
  ASSERT_GT(size, 8u * 4096u);
  for (const auto cut : {size / 2, size / 3, std::uintmax_t{100}, std::uintmax_t{4096 + 17}}) {
    SCOPED_TRACE("cut to " + std::to_string(cut) + " of " + std::to_string(size) + " bytes");
    const std::string copy = folder.file("cut-" + std::to_string(cut) + ".sqlite");
    fs::copy_file(path, copy);
    fs::resize_file(copy, cut);
    read_everything_or_refuse(copy, OpenMode::read_only, kTrials);
    read_everything_or_refuse(copy, OpenMode::read_write, kTrials);
  }
  const std::string half = folder.file("half.sqlite");
  fs::copy_file(path, half);
  fs::resize_file(half, size / 2);
  expect_refused([&] { ExperienceStore::open(half, walking(), OpenMode::read_only).trials(); }, {half, "damaged"});
}

// A child process's work: wait at the barrier, then open the (new) store and append 50 trials
// in a run of its own. Returns the exit code; never returns into the test framework.
[[noreturn]] void child_appends(int barrier, const std::string& path, int child) {
  char byte = 0;
  while (read(barrier, &byte, 1) < 0) {
  }  // EOF when the parent closes its end: all children start together
  int code = 0;
  try {
    ExperienceStore store = ExperienceStore::open(path, walking(), OpenMode::read_write);
    const std::int64_t run = store.begin_run(run_info("child " + std::to_string(child), static_cast<std::uint64_t>(child)));
    for (int k = 0; k < 50; ++k) store.append(plain_trial(run, k));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "child %d: %s\n", child, e.what());
    code = 1;
  }
  _exit(code);
}

TEST(ExperienceStore, FourProcessesCreateAndFillOneNewStoreAtOnce) {
  const TempFolder folder;
  for (int round = 0; round < 3; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    const std::string path = folder.file("shared-" + std::to_string(round) + ".sqlite");
    int barrier[2];
    ASSERT_EQ(pipe(barrier), 0);
    std::vector<pid_t> children;
    for (int child = 0; child < 4; ++child) {
      const pid_t pid = fork();
      ASSERT_GE(pid, 0);
      if (pid == 0) {
        close(barrier[1]);
        child_appends(barrier[0], path, child);
      }
      children.push_back(pid);
    }
    close(barrier[0]);
    close(barrier[1]);  // the start signal
    for (const pid_t pid : children) {
      int status = 0;
      ASSERT_EQ(waitpid(pid, &status, 0), pid);
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child " << pid << " status " << status;
    }
    ExperienceStore store = ExperienceStore::open(path, walking(), OpenMode::read_only);
    EXPECT_EQ(store.trial_count(), 200u);
    const std::vector<StoredRun> runs = store.runs();
    ASSERT_EQ(runs.size(), 4u);
    std::set<std::string> labels;
    for (const StoredRun& run : runs) labels.insert(run.info.label);
    EXPECT_EQ(labels, (std::set<std::string>{"child 0", "child 1", "child 2", "child 3"}));
    const std::vector<StoredTrial> trials = store.trials();
    ASSERT_EQ(trials.size(), 200u);
    for (std::size_t i = 0; i < trials.size(); ++i) {
      EXPECT_EQ(trials[i].run_id, runs[i / 50].id);
      expect_same_trial(trials[i], plain_trial(runs[i / 50].id, static_cast<int>(i % 50)));
    }
  }
}

TEST(ExperienceStore, LockedBeyondTheBusyTimeoutIsRefusedThenWorksAfterRelease) {
  const TempFolder folder;
  const std::string path = folder.file("store.sqlite");
  ExperienceStore writer = ExperienceStore::open(path, walking(), OpenMode::read_write);
  const std::int64_t run = writer.begin_run(run_info("first", 1));
  writer.append(plain_trial(run, 0));
  ExperienceStore waiting = ExperienceStore::open(path, walking(), OpenMode::read_write, 200ms);
  RawConnection holder(path);
  holder.run("BEGIN EXCLUSIVE");
  const auto start = std::chrono::steady_clock::now();
  expect_refused([&] { waiting.append(plain_trial(run, 1)); }, {path, "locked", "200 ms"});
  EXPECT_GE(std::chrono::steady_clock::now() - start, 150ms);  // it waited, then gave up
  expect_refused([&] { waiting.begin_run(run_info("second", 2)); }, {"locked", "200 ms"});
  EXPECT_EQ(waiting.trial_count(), 1u);  // WAL: reading goes on under another's write lock
  ExperienceStore::open(path, walking(), OpenMode::read_write, 200ms);  // opening an existing store is a read
  holder.run("ROLLBACK");
  waiting.append(plain_trial(run, 1));
  const std::vector<StoredTrial> trials = writer.trials();
  ASSERT_EQ(trials.size(), 2u);
  expect_same_trial(trials[1], plain_trial(run, 1));
  EXPECT_EQ(writer.runs().size(), 1u);  // the refused begin_run left no run
}

TEST(ExperienceStore, BadWritesAreRefusedNamingTheFieldAndNothingIsWritten) {
  const TempFolder folder;
  const std::string path = folder.file("store.sqlite");
  ExperienceStore store = ExperienceStore::open(path, walking(), OpenMode::read_write);
  const std::int64_t run = store.begin_run(run_info("r", 3));
  store.append(plain_trial(run, 0));

  StoredTrial short_omega = plain_trial(run, 1);
  short_omega.omega.pop_back();
  expect_error_mentioning([&] { store.append(short_omega); }, {path, "omega", "2 values", "step_length"});
  StoredTrial long_context = plain_trial(run, 1);
  long_context.context.push_back(3.0);
  expect_error_mentioning([&] { store.append(long_context); }, {"context", "3 values", "payload_kg"});
  StoredTrial nan_objective = plain_trial(run, 1);
  nan_objective.objective = std::nan("");
  expect_error_mentioning([&] { store.append(nan_objective); }, {"objective", "nan", "finite"});
  StoredTrial inf_cost = plain_trial(run, 1);
  inf_cost.j_T = std::numeric_limits<double>::infinity();
  expect_error_mentioning([&] { store.append(inf_cost); }, {"j_T", "inf"});
  StoredTrial nan_omega = plain_trial(run, 1);
  nan_omega.omega[1] = std::nan("");
  expect_error_mentioning([&] { store.append(nan_omega); }, {"omega[1]", "step_height", "nan"});
  StoredTrial negative = plain_trial(run, -1);
  expect_error_mentioning([&] { store.append(negative); }, {"trial number -1"});
  expect_error_mentioning([&] { store.append(plain_trial(run, 0)); }, {path, "run_id " + std::to_string(run) + " trial 0", "already"});
  expect_error_mentioning([&] { store.append(plain_trial(run + 99, 0)); }, {"no run with id " + std::to_string(run + 99)});
  RunInfo bad_run = run_info("bad", 1);
  bad_run.context = {1.0, std::numeric_limits<double>::infinity()};
  expect_error_mentioning([&] { store.begin_run(bad_run); }, {"context[1]", "floor_friction", "inf"});

  EXPECT_EQ(store.trial_count(), 1u);
  EXPECT_EQ(store.runs().size(), 1u);
  expect_same_trial(store.trials().at(0), plain_trial(run, 0));
}

TEST(ExperienceStore, NewerFormatAndMissingMetaRowsAreRefused) {
  const TempFolder folder;
  const std::string path = folder.file("store.sqlite");
  ExperienceStore::open(path, walking(), OpenMode::read_write);
  RawConnection raw(path);
  raw.run("UPDATE meta SET value = '2' WHERE key = 'format_version'");
  for (const OpenMode mode : {OpenMode::read_write, OpenMode::read_only})
    expect_refused([&] { ExperienceStore::open(path, walking(), mode); }, {path, "format_version 2", "newer"});
  expect_refused([&] { ExperienceStore::read_identity(path); }, {"format_version 2"});
  raw.run("UPDATE meta SET value = 'one' WHERE key = 'format_version'");
  expect_refused([&] { ExperienceStore::open(path, walking(), OpenMode::read_only); }, {"format_version", "'one'"});
  raw.run("UPDATE meta SET value = '1' WHERE key = 'format_version'");
  raw.run("UPDATE meta SET value = '[\"a\", 3]' WHERE key = 'context_names'");
  expect_refused([&] { ExperienceStore::open(path, walking(), OpenMode::read_only); }, {"context_names", "JSON array of names"});
  raw.run("UPDATE meta SET value = '[\"payload_kg\", \"floor_friction\"]' WHERE key = 'context_names'");
  ExperienceStore::open(path, walking(), OpenMode::read_only);  // whole again
  raw.run("DELETE FROM meta WHERE key = 'variable_names'");
  expect_refused([&] { ExperienceStore::open(path, walking(), OpenMode::read_write); }, {path, "no row variable_names"});
  EXPECT_EQ(raw.text_of("SELECT count(*) FROM meta WHERE key = 'variable_names'"), "0");  // not silently re-made
}

TEST(ExperienceStore, ValuesReadBackThatWereNotWrittenNameTableRowAndColumn) {
  const TempFolder folder;
  const std::string path = folder.file("store.sqlite");
  ExperienceStore store = ExperienceStore::open(path, walking(), OpenMode::read_write);
  const std::int64_t run = store.begin_run(run_info("r", 3));
  store.append(plain_trial(run, 4));
  const std::string row = "row (run_id " + std::to_string(run) + ", trial 4)";
  RawConnection raw(path);
  raw.run("UPDATE trials SET context = '[1]'");
  expect_error_mentioning([&] { store.trials(); }, {path, "table trials", row, "column context", "'[1]'"});
  raw.run("UPDATE trials SET context = '[1.5, 0.8]', omega = '[1, \"a\", 3]'");
  expect_error_mentioning([&] { store.trials(); }, {"table trials", row, "column omega"});
  raw.run("UPDATE trials SET omega = '[1, 2, 3]', objective = 'abc'");
  expect_error_mentioning([&] { store.trials(); }, {"table trials", row, "column objective", "'abc'"});
  raw.run("UPDATE trials SET objective = 1.0, success = 5");
  expect_error_mentioning([&] { store.trials(); }, {row, "column success"});
  raw.run("UPDATE runs SET seed = '-1'");
  expect_error_mentioning([&] { store.runs(); }, {path, "table runs", "row (id " + std::to_string(run) + ")", "column seed", "'-1'"});
  raw.run("UPDATE runs SET seed = '3', context = '[1, 2, 3]'");
  expect_error_mentioning([&] { store.runs(); }, {"table runs", "column context"});
}

}  // namespace
}  // namespace wbtune::experience
