// libFuzzer target for the reading and scoring of a trial program's log
// (scenario/executed_trial.hpp; scripts/run-fuzz.sh): whatever the bytes, they are either a log
// scored into an outcome or a LogRefused. Any other exception, a crash, a leak or undefined
// behaviour (the build has ASan + UBSan) is a finding. The reference is the obstacle scenario's
// nominal trial; the seeds are logs of its trials (write_log_seeds.cpp), with trial id "fuzz".
#include "wbtune/scenario/executed_trial.hpp"
#include "wbtune/scenario/scenario_loader.hpp"
#include "wbtune/scenario/trial_runner.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace {

struct Setting {
  wbtune::scenario::TrialRunner runner{wbtune::scenario::load_scenario(WBTUNE_SOURCE_DIR "/scenarios/obstacle_avoidance.yaml")};
  wbtune::scenario::TrialReference reference = runner.reference(runner.default_omega());
};

const Setting& setting() {
  static const auto* s = new Setting;  // built once, kept for the process (no leak report at exit)
  return *s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const Setting& s = setting();
  try {
    const auto log = wbtune::scenario::parse_executed_trial(text, "fuzz-input.csv", s.reference, "fuzz");
    (void)wbtune::scenario::score_executed_trial(s.runner.scenario(), s.reference, log, "fuzz-input.csv");
  } catch (const wbtune::scenario::LogRefused&) {
  }
  return 0;
}
