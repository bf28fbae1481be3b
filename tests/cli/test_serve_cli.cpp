// `wbtune serve` and `optimize --trial-command` as a user starts them: the address printed, a
// refusal to listen beyond the loopback without a token, SIGINT stopping the server cleanly, and
// the command-line errors of a trial command.
#include "wbtune_process.hpp"

#include <gtest/gtest.h>

#include <cctype>

namespace wbtune::cli::testing {
namespace {

TEST(ServeCli, ListensOnTheLoopbackAndStopsOnSigint) {
  const auto dir = fresh_dir("serve_sigint");
  WbtuneProcess serve({"serve", "--root", (dir / "root").string(), "--port", "0"}, dir);
  const std::string listening = "listening on http://127.0.0.1:";
  std::string out;
  for (int i = 0; i < 400 && out.find(listening) == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    out = read_file(dir / "stdout.txt");
  }
  ASSERT_NE(out.find(listening), std::string::npos) << out;
  EXPECT_NE(std::isdigit(static_cast<unsigned char>(out[out.find(listening) + listening.size()])), 0) << out;
  serve.send(SIGINT);
  const Finished f = serve.wait();
  EXPECT_TRUE(f.exited);
  EXPECT_EQ(f.exit_code, 130) << f.err;
  EXPECT_NE(f.out.find("continue the studies with `wbtune serve --root"), std::string::npos) << f.out;
}

TEST(ServeCli, RefusesToListenBeyondTheLoopbackWithoutAToken) {
  const auto dir = fresh_dir("serve_no_token");
  const Finished f = run_wbtune({"serve", "--root", (dir / "root").string(), "--host", "0.0.0.0", "--port", "0"}, dir);
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.err.find("listens beyond the loopback: give a token"), std::string::npos) << f.err;
}

TEST(TrialCommandCli, AnUnknownPlaceholderIsRefusedBeforeAnyTrial) {
  const auto dir = fresh_dir("trial_command_placeholder");
  const Finished f = run_wbtune({"optimize", std::string(WBTUNE_SOURCE_DIR) + "/scenarios/obstacle_avoidance.yaml", "--out",
                                 (dir / "out").string(), "--trial-command", "robot {referense}"},
                                dir);
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.err.find("unknown placeholder {referense}"), std::string::npos) << f.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "trials.jsonl"));
}

}  // namespace
}  // namespace wbtune::cli::testing
