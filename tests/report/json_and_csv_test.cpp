// Reading the results files: typed fields with clear errors, CSV rows, trials.jsonl lines.
#include "results_fixture.hpp"
#include "../common/expect_error.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/report/csv_table.hpp"
#include "wbtune/report/gnuplot.hpp"
#include "wbtune/report/html_report.hpp"
#include "wbtune/report/json_fields.hpp"
#include "wbtune/report/results_reader.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

namespace wbtune::report {
namespace {
namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;


fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path file = fs::temp_directory_path() / name;
  std::ofstream(file) << text;
  return file;
}

TEST(JsonFields, ReadsTypedFieldsAndNamesTheDottedPathOfABadOne) {
  const nlohmann::json json = nlohmann::json::parse(R"({"a": 1.5, "n": 3, "s": "x", "v": [1, 2], "o": {"b": "text"}})");
  const JsonFields f(json, "file.json");
  EXPECT_EQ(f.number("a"), 1.5);
  EXPECT_EQ(f.integer("n"), 3);
  EXPECT_EQ(f.string("s"), "x");
  EXPECT_EQ(f.numbers("v"), (std::vector<double>{1, 2}));
  EXPECT_FALSE(f.optional_number("missing").has_value());
  EXPECT_THAT(error_of([&] { f.object("o").number("b"); }),
              AllOf(HasSubstr("file.json"), HasSubstr("'o.b'"), HasSubstr("must be a number"), HasSubstr("\"text\"")));
  EXPECT_THAT(error_of([&] { f.integer("a"); }), AllOf(HasSubstr("'a'"), HasSubstr("integer")));
  EXPECT_THAT(error_of([&] { f.strings("missing"); }), AllOf(HasSubstr("missing field 'missing'")));
}

TEST(JsonFields, MalformedJsonFileGivesFileAndLine) {
  const fs::path file = write_file("wbtune_report_bad.json", "{\n  \"a\": 1,\n  \"b\": [1, 2,,]\n}\n");
  EXPECT_THAT(error_of([&] { read_json_file(file); }), AllOf(HasSubstr(file.string()), HasSubstr("line 3")));
}

TEST(CsvTable, ReadsHeaderWithSpacesAndDropsAHalfWrittenLastRow) {
  const fs::path file = write_file("wbtune_report_ok.csv", "t, a , b\n0, 1, 2\n0.01, 1.5, -2e-3\n0.02, 1.7");
  const CsvTable table = read_csv(file);
  EXPECT_EQ(table.columns, (std::vector<std::string>{"t", "a", "b"}));
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_TRUE(table.dropped_partial_last_row);
  EXPECT_EQ(table.values("b"), (std::vector<double>{2.0, -2e-3}));
  EXPECT_THAT(error_of([&] { table.column("c"); }), AllOf(HasSubstr("no column 'c'"), HasSubstr("t, a, b")));
}

TEST(CsvTable, BadNumberInsideTheFileNamesLineAndColumn) {
  const fs::path file = write_file("wbtune_report_bad.csv", "t, a\n0, 1\n0.01, oops\n0.02, 3\n");
  EXPECT_THAT(error_of([&] { read_csv(file); }),
              AllOf(HasSubstr(file.string()), HasSubstr("line 3"), HasSubstr("'a'"), HasSubstr("oops")));
  const fs::path extra = write_file("wbtune_report_wide.csv", "t, a\n0, 1, 5\n0.01, 2\n");
  EXPECT_THAT(error_of([&] { read_csv(extra); }), AllOf(HasSubstr("line 2"), HasSubstr("3 fields, expected 2")));
}

// A named pipe where a trial's CSV log should be (issue 18): refused without opening it, which
// would block the report for ever.
TEST(CsvTable, ANamedPipeIsRefusedWithoutBeingOpened) {
  const fs::path fifo = fs::temp_directory_path() / ("wbtune_report_fifo_" + std::to_string(::getpid()) + ".csv");
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_THAT(error_of([&] { read_csv(fifo); }), AllOf(HasSubstr(fifo.string()), HasSubstr("not a regular file")));
  fs::remove(fifo);
}

TEST(ResultsReader, HalfWrittenLastTrialLineIsSkippedWithAWarning) {
  testing::FixtureOptions options;
  options.half_written_last_line = true;
  const fs::path dir = testing::make_results_dir("half_line", options);
  const TrialHistory log = read_trials(dir);
  ASSERT_EQ(log.trials.size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(log.trials[static_cast<std::size_t>(i)].trial, i);
  ASSERT_EQ(log.warnings.size(), 1u);
  EXPECT_THAT(log.warnings[0], AllOf(HasSubstr("line 9"), HasSubstr("skipped")));
  EXPECT_EQ(log.trials[3].failure.value_or(""), "hand stuck under the <plate>");
  EXPECT_FALSE(log.trials[7].failure.has_value());
  EXPECT_DOUBLE_EQ(log.trials[7].cost.j_T_normalised.value(), 0.35);
  EXPECT_FALSE(log.trials[0].closest_goal_error_m.has_value());  // an older log's line
  EXPECT_DOUBLE_EQ(log.trials[2].closest_goal_error_m.value(), 0.052);
}

TEST(ResultsReader, MalformedTrialLineBeforeTheLastIsAnErrorWithItsLineNumber) {
  const fs::path dir = testing::make_results_dir("bad_middle_line");
  std::ifstream in(dir / "trials.jsonl");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  in.close();
  lines[2] = lines[2].substr(0, lines[2].size() / 2);
  std::ofstream out(dir / "trials.jsonl");
  for (const auto& line : lines) out << line << "\n";
  out.close();
  EXPECT_THAT(error_of([&] { read_trials(dir); }), AllOf(HasSubstr("trials.jsonl:3"), HasSubstr("malformed JSON")));
}

TEST(ResultsReader, SummaryErrorsNameTheFileAndField) {
  const fs::path dir = testing::make_results_dir("summary_errors", {.surrogate = false, .qpos = false, .trial_csv = false});
  const fs::path file = dir / "summary.json";
  nlohmann::json summary = read_json_file(file);
  const Summary good = read_summary(dir);
  EXPECT_EQ(good.omega_names, (std::vector<std::string>{"z'", "t'"}));
  EXPECT_EQ(good.optimized.trial, 7);
  EXPECT_EQ(good.snapshot_times.size(), 4u);
  ASSERT_TRUE(good.camera.complete());
  EXPECT_DOUBLE_EQ(*good.camera.distance, 1.7);

  nlohmann::json bad = summary;
  bad["optimized"].erase("omega");
  std::ofstream(file) << bad.dump();
  EXPECT_THAT(error_of([&] { read_summary(dir); }), AllOf(HasSubstr(file.string()), HasSubstr("'optimized.omega'")));

  bad = summary;
  bad["nominal"]["omega"] = {1.0, 2.0, 3.0};
  std::ofstream(file) << bad.dump();
  EXPECT_THAT(error_of([&] { read_summary(dir); }), AllOf(HasSubstr("'nominal.omega'"), HasSubstr("3 entries, expected 2")));

  bad = summary;
  bad["camera"]["distance"] = "far";
  std::ofstream(file) << bad.dump();
  EXPECT_THAT(error_of([&] { read_summary(dir); }), AllOf(HasSubstr("'camera.distance'"), HasSubstr("a number")));

  std::ofstream(file) << "{\n\"scenario\": \"x\",\n\"omega_names\": [\"a\"\n}";
  EXPECT_THAT(error_of([&] { read_summary(dir); }), AllOf(HasSubstr(file.string()), HasSubstr("line 4")));

  fs::remove(file);
  EXPECT_THAT(error_of([&] { read_summary(dir); }), AllOf(HasSubstr("no summary.json"), HasSubstr(dir.string())));
}

// Issue 13 item 6b: the summary's result is the best trial observed and the optimiser's
// recommendation is a separate field; the report shows both, and a summary written before the
// recommendation was recorded (no "recommended") or an interrupted run's (null) still reads.
TEST(ResultsReader, RecommendationIsReadBesideTheBestObservedAndShownAsSuch) {
  const fs::path dir = testing::make_results_dir("recommended", {.surrogate = false, .qpos = false, .trial_csv = false});
  const fs::path file = dir / "summary.json";
  const nlohmann::json summary = read_json_file(file);
  nlohmann::json with = summary;
  with["recommended"] = {{"trial", 8}, {"success", false}, {"goal_error_m", 0.162}, {"omega", {0.25, 0.5}}, {"cost", 2.5}, {"fell", false}};
  std::ofstream(file) << with.dump();
  const Summary read = read_summary(dir);
  ASSERT_TRUE(read.optimisation.has_value());
  ASSERT_TRUE(read.optimisation->recommended.has_value());
  EXPECT_EQ(read.optimisation->recommended->trial, 8);
  EXPECT_FALSE(read.optimisation->recommended->success);
  EXPECT_EQ(read.optimisation->recommended->goal_error_m, 0.162);
  EXPECT_EQ(read.optimized.trial, 7);
  const std::string html = render_html(read, TrialHistory{}, {}, {});
  EXPECT_THAT(html, HasSubstr("<tr><th>optimised (best observed)</th><td class=num>7</td><td><span class=ok>yes"));
  EXPECT_THAT(html, HasSubstr("<tr><th>optimiser&#39;s recommendation</th><td class=num>8</td><td><span class=bad>no</span></td>"
                              "<td class=num>162.0 mm"));
  EXPECT_THAT(html, HasSubstr("<dt>stopped</dt><dd>confidence 99.2 % reached the target</dd>"));
  EXPECT_THAT(html, HasSubstr("<dt>failed trials before the first success</dt><dd>0 falls, 0 QP failures, 6 other</dd>"));

  for (const bool null : {true, false}) {
    nlohmann::json older = summary;
    if (null) older["recommended"] = nullptr;
    else older.erase("recommended");
    std::ofstream(file) << older.dump();
    const Summary s = read_summary(dir);
    ASSERT_TRUE(s.optimisation.has_value());
    EXPECT_FALSE(s.optimisation->recommended.has_value()) << (null ? "null" : "absent");
    EXPECT_THAT(render_html(s, TrialHistory{}, {}, {}), ::testing::Not(HasSubstr("recommendation"))) << (null ? "null" : "absent");
  }

  with["recommended"]["omega"] = {0.25};
  std::ofstream(file) << with.dump();
  EXPECT_THAT(error_of([&] { read_summary(dir); }), AllOf(HasSubstr("'recommended.omega'"), HasSubstr("1 entries, expected 2")));
}

TEST(ResultsReader, SurrogateShapeMismatchIsReported) {
  const fs::path dir = testing::make_results_dir("surrogate_shape", {.qpos = false, .trial_csv = false});
  ASSERT_TRUE(read_surrogate(dir).has_value());
  nlohmann::json surrogate = read_json_file(dir / "surrogate.json");
  surrogate["mean"].erase(surrogate["mean"].size() - 1);
  std::ofstream(dir / "surrogate.json") << surrogate.dump();
  EXPECT_THAT(error_of([&] { read_surrogate(dir); }), AllOf(HasSubstr("'mean'"), HasSubstr("43 x 46"), HasSubstr("44 x 46")));
  fs::remove(dir / "surrogate.json");
  EXPECT_FALSE(read_surrogate(dir).has_value());
}

TEST(TextQuoting, GnuplotStringsDoubleSingleQuotesAndHtmlIsEscaped) {
  EXPECT_EQ(gnuplot_quote("z'"), "'z'''");
  EXPECT_EQ(gnuplot_quote("a\nb"), "'a b'");
  EXPECT_EQ(axis_label("t'", "s"), "t' [s]");
  EXPECT_EQ(axis_label("w", ""), "w");
  EXPECT_EQ(html_escape("<a href=\"x\">&'"), "&lt;a href=&quot;x&quot;&gt;&amp;&#39;");
}

}  // namespace
}  // namespace wbtune::report
