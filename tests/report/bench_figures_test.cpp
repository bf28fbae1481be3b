// The figures a benchmark prints (record/bench_figures.hpp): the --json line reads back into the
// same figures, names sorted, numbers keep their kind (1 and 1.0 differ), null stays null; the
// text form is one "  name = value" line per figure; a nested value or a line that is not a
// JSON object is an error naming the figure.
#include "wbtune/common/error.hpp"
#include "wbtune/record/bench_figures.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>

namespace wbtune::record {
namespace {

BenchFigures sample() {
  BenchFigures f;
  f.set("z_ratio", 2.5);
  f.set("a_count", 3);
  f.set("rows", std::int64_t{57});
  f.set("size", std::size_t{4});
  f.set("converged", true);
  f.set("shape", "floating_icub");
  f.set("first_success_s", std::optional<double>{});
  f.set("iterations_median", 1.0);
  return f;
}

TEST(BenchFigures, JsonLineIsSortedAndKeepsNumberKinds) {
  EXPECT_EQ(sample().json_line(),
            R"({"a_count":3,"converged":true,"first_success_s":null,"iterations_median":1.0,"rows":57,)"
            R"("shape":"floating_icub","size":4,"z_ratio":2.5})");
}

TEST(BenchFigures, ReadsBackWhatItWrote) {
  const BenchFigures f = sample();
  const BenchFigures back = BenchFigures::from_json_line(f.json_line());
  EXPECT_EQ(back, f);
  EXPECT_EQ(back.json_line(), f.json_line());
  EXPECT_TRUE(std::holds_alternative<std::int64_t>(back.values().at("a_count")));
  EXPECT_TRUE(std::holds_alternative<double>(back.values().at("iterations_median")));
  EXPECT_TRUE(std::holds_alternative<std::monostate>(back.values().at("first_success_s")));
}

TEST(BenchFigures, TextHasOneLinePerFigure) {
  BenchFigures f;
  f.set("b", "x");
  f.set("a", 0.5);
  EXPECT_EQ(f.text(), "  a = 0.5\n  b = \"x\"\n");
}

TEST(BenchFigures, RefusesNestedValuesAndNonObjects) {
  try {
    BenchFigures::from_json_line(R"({"ok": 1, "bad": [1, 2]})");
    FAIL() << "a nested value was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'bad'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(BenchFigures::from_json_line("[1, 2]"), Error);
  EXPECT_THROW(BenchFigures::from_json_line("{\"a\": "), Error);
}

}  // namespace
}  // namespace wbtune::record
