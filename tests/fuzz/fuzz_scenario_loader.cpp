// libFuzzer target for the scenario loader (scripts/run-fuzz.sh): whatever the bytes, loading
// them either gives a scenario or throws wbtune::Error. Any other exception, a crash, a leak
// or undefined behaviour (the build has ASan + UBSan) is a finding.
#include "wbtune/common/error.hpp"
#include "wbtune/scenario/scenario_loader.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // Relative model paths resolve as for a file in scenarios/, so the shipped seeds load.
    (void)wbtune::scenario::parse_scenario(text, "fuzz-input.yaml", WBTUNE_SOURCE_DIR "/scenarios");
  } catch (const wbtune::Error&) {
  }
  return 0;
}
