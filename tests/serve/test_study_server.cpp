// `wbtune serve` over HTTP (a real server on a free port of 127.0.0.1, a cpp-httplib client).
#include "../execution/execution_test_support.hpp"

#include "wbtune/optim/task_optimization.hpp"
#include "wbtune/record/trial_record.hpp"
#include "wbtune/serve/study_server.hpp"

#include <httplib.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

namespace wbtune::serve {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// A server on a free port, listening in a thread, stopped when the object goes.
class RunningServer {
 public:
  explicit RunningServer(ServeSettings settings) : server_(std::move(settings)), port_(server_.bind()), thread_([this] { server_.listen(); }) {}
  ~RunningServer() {
    server_.stop();
    thread_.join();
  }
  httplib::Client client(const std::string& token = "") const {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(120, 0);
    if (!token.empty()) c.set_bearer_token_auth(token.c_str());
    return c;
  }

 private:
  StudyServer server_;
  int port_;
  std::thread thread_;
};

ServeSettings settings_for(const std::string& name) {
  ServeSettings s;
  s.root = execution::testing::temp_dir(name);
  s.port = 0;
  s.trial_timeout_s = 60;
  s.attempts = 2;
  return s;
}

std::string scenario_file(const std::string& file) {
  return execution::testing::write_temp(file, scenario::testing::shipped_yaml(file));
}

Json body_of(const httplib::Result& r) {
  EXPECT_TRUE(r) << "no answer";
  if (!r) return {};
  return Json::parse(r->body);
}

void create(httplib::Client& c, const std::string& name, const std::string& scenario, int max_trials) {
  const auto r = c.Post("/studies", Json{{"name", name}, {"scenario", scenario}, {"max_trials", max_trials}}.dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
}

// The robot: wbtune's own rollout of the asked reference, its log as a trial program writes it.
std::string play(const scenario::TrialRunner& runner, const Json& asked) {
  const std::vector<double> values = asked["reference"]["omega"]["values"].get<std::vector<double>>();
  const Eigen::VectorXd omega = Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  scenario::TrialLogFiles logs;
  logs.executed_csv = execution::testing::write_temp("serve_robot_log.csv", "");
  runner.run(omega, logs);  // no trial id line: the tell's URL names the trial
  return execution::testing::read_text(logs.executed_csv);
}

// Asks and tells until the study is done; returns the number of trials told.
int robot_loop(httplib::Client& c, const std::string& study, const scenario::TrialRunner& runner, int max_tells = 1000) {
  int told = 0;
  while (told < max_tells) {
    const Json asked = body_of(c.Post("/studies/" + study + "/ask?wait=30", "", "application/json"));
    if (asked.contains("done")) break;
    if (!asked.contains("trial_id")) continue;  // 202: ask again
    const auto r = c.Post(asked["tell"].get<std::string>(), play(runner, asked), "text/csv");
    EXPECT_TRUE(r && r->status == 200) << (r ? r->body : "no answer");
    ++told;
  }
  return told;
}

std::vector<record::TrialRecord> in_process(const scenario::TrialRunner& runner, const std::string& name, int max_trials) {
  optim::TaskOptimizationOptions options;
  options.out_dir = execution::testing::temp_dir(name);
  options.max_trials = max_trials;
  optim::optimize_task(runner, options);
  return record::read_trial_log(options.out_dir + "/trials.jsonl").records;
}

void expect_same_trials(const std::string& folder, const std::vector<record::TrialRecord>& expected) {
  const auto trials = record::read_trial_log(folder + "/trials.jsonl").records;
  ASSERT_EQ(trials.size(), expected.size());
  for (std::size_t i = 0; i < trials.size(); ++i) {
    for (std::size_t k = 0; k < trials[i].omega.size(); ++k) EXPECT_NEAR(trials[i].omega[k], expected[i].omega[k], 1e-9);
    EXPECT_NEAR(trials[i].cost.objective, expected[i].cost.objective, 1e-9) << "trial " << i;
  }
}

TEST(Serve, ARobotLoopOverHttpGivesTheInProcessTrials) {
  for (const char* shipped : {"obstacle_avoidance.yaml", "heavy_weight.yaml"}) {
    SCOPED_TRACE(shipped);
    const std::string file = scenario_file(shipped);
    const scenario::TrialRunner runner(scenario::load_scenario(file));
    const auto expected = in_process(runner, std::string("serve_expected_") + shipped, 3);
    const ServeSettings settings = settings_for(std::string("serve_root_") + shipped);
    {
      RunningServer server(settings);
      httplib::Client c = server.client();
      create(c, "study", file, 3);
      EXPECT_EQ(robot_loop(c, "study", runner), 4);
      const Json summary = body_of(c.Get("/studies/study/summary"));
      EXPECT_EQ(summary["trials"], 4);
      EXPECT_EQ(body_of(c.Get("/studies/study/trials"))["trials"].size(), 4u);
      EXPECT_EQ(body_of(c.Get("/studies/study"))["state"], "finished");
    }
    expect_same_trials(settings.root + "/study", expected);
    EXPECT_TRUE(fs::exists(settings.root + "/study/report.html"));
    EXPECT_TRUE(fs::exists(settings.root + "/studies.json"));
  }
}

TEST(Serve, TheRequestCorpusIsRefusedClearlyAndNothingIsLost) {
  const std::string file = scenario_file("obstacle_avoidance.yaml");
  const scenario::TrialRunner runner(scenario::load_scenario(file));
  ServeSettings settings = settings_for("serve_corpus");
  settings.token = "a-token-of-sixteen-or-more";
  RunningServer server(settings);
  httplib::Client c = server.client(settings.token);
  const auto expect_refusal = [](const httplib::Result& r, int status, const std::string& words) {
    ASSERT_TRUE(r) << "no answer";
    EXPECT_EQ(r->status, status) << r->body;
    const std::string error = Json::parse(r->body).value("error", "");
    EXPECT_NE(error.find(words), std::string::npos) << error;
  };
  // The token.
  expect_refusal(server.client().Get("/studies"), 401, "no token");
  expect_refusal(server.client("another-token-entirely").Get("/studies"), 401, "the token is wrong");
  // Bodies and names.
  expect_refusal(c.Post("/studies", "{\"name\": \"x\",", "application/json"), 400, "POST /studies: the body is not JSON");
  expect_refusal(c.Post("/studies", Json{{"name", "x"}, {"scenario", file}, {"budget", 3}}.dump(), "application/json"), 400,
                 "unknown field 'budget'");
  expect_refusal(c.Post("/studies", Json{{"name", "../x"}, {"scenario", file}}.dump(), "application/json"), 400, "name '../x'");
  expect_refusal(c.Post("/studies", Json{{"name", "x"}, {"scenario", "/no/such.yaml"}}.dump(), "application/json"), 400, "/no/such.yaml");
  expect_refusal(c.Post("/studies/nobody/ask", "", "application/json"), 404, "no study 'nobody'");
  expect_refusal(c.Get("/nowhere"), 404, "no route GET /nowhere");
  create(c, "corpus", file, 2);
  expect_refusal(c.Post("/studies", Json{{"name", "corpus"}, {"scenario", file}}.dump(), "application/json"), 409, "exists already");
  // Tells that do not fit.
  const Json asked = body_of(c.Post("/studies/corpus/ask", "", "application/json"));
  ASSERT_TRUE(asked.contains("trial_id")) << asked.value("error", "");
  const std::string id = asked["trial_id"];
  expect_refusal(c.Post("/studies/corpus/trials/trial_0007-0000000000000000/log", "t\n0\n", "text/csv"), 409, "was not asked");
  expect_refusal(c.Post("/studies/corpus/trials/" + id + "/log", std::string(100u << 20, 'x'), "text/csv"), 413, "larger");
  const auto refused = c.Post("/studies/corpus/trials/" + id + "/log", "t,act_x\n0,nan\n", "text/csv");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 422);
  EXPECT_EQ(Json::parse(refused->body)["attempts_left"], 1);
  EXPECT_NE(refused->body.find("no column 'act_y'"), std::string::npos) << refused->body;
  // The same trial is asked again, and its good log is taken; a second tell is refused.
  const Json again = body_of(c.Post("/studies/corpus/ask", "", "application/json"));
  EXPECT_EQ(again["trial_id"], id);
  EXPECT_EQ(again["attempt"], 2);
  const std::string log = play(runner, again);
  const auto accepted = c.Post("/studies/corpus/trials/" + id + "/log", Json{{"log", log}}.dump(), "application/json");
  ASSERT_TRUE(accepted);
  EXPECT_EQ(accepted->status, 200) << accepted->body;
  expect_refusal(c.Post("/studies/corpus/trials/" + id + "/log", log, "text/csv"), 409, "told already");
  // Nothing was lost: the study goes on to its end, with every trial logged.
  robot_loop(c, "corpus", runner);
  EXPECT_EQ(body_of(c.Get("/studies/corpus/summary"))["trials"], 3);
  EXPECT_TRUE(fs::exists(settings.root + "/corpus/trial_0000_executed.refused-1.csv"));
}

TEST(Serve, AStudySurvivesARestartAndContinuesWithResume) {
  const std::string file = scenario_file("obstacle_avoidance.yaml");
  const scenario::TrialRunner runner(scenario::load_scenario(file));
  const auto expected = in_process(runner, "serve_restart_expected", 4);
  ServeSettings settings = settings_for("serve_restart");
  {
    RunningServer server(settings);
    httplib::Client c = server.client();
    create(c, "restart", file, 4);
    EXPECT_EQ(robot_loop(c, "restart", runner, 2), 2);
  }  // the server stops: the study is interrupted after two trials
  try {
    StudyServer again(settings);  // the root holds studies: refused without --resume
    ADD_FAILURE() << "a root with studies was taken without resume";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--root"), std::string::npos) << e.what();
  }
  settings.resume = true;
  {
    RunningServer server(settings);
    httplib::Client c = server.client();
    EXPECT_EQ(robot_loop(c, "restart", runner), 3);
    EXPECT_EQ(body_of(c.Get("/studies/restart"))["state"], "finished");
  }
  expect_same_trials(settings.root + "/restart", expected);
}

TEST(Serve, ATrialNeverToldTimesOutIntoAFailedTrial) {
  const std::string file = scenario_file("obstacle_avoidance.yaml");
  ServeSettings settings = settings_for("serve_timeout");
  settings.trial_timeout_s = 0.5;
  RunningServer server(settings);
  httplib::Client c = server.client();
  create(c, "timeout", file, 1);
  const Json first = body_of(c.Post("/studies/timeout/ask", "", "application/json"));
  ASSERT_EQ(first["trial"], 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));  // past the timeout
  const Json next = body_of(c.Post("/studies/timeout/ask?wait=30", "", "application/json"));
  EXPECT_EQ(next["trial"], 1) << next.value("error", "");
  const auto trials = body_of(c.Get("/studies/timeout/trials"))["trials"];
  ASSERT_EQ(trials.size(), 1u);
  EXPECT_NE(trials[0]["failure"].get<std::string>().find("timeout: no log was told within 0.5 s"), std::string::npos) << trials[0].dump();
  const auto late = c.Post(first["tell"].get<std::string>(), "t\n", "text/csv");
  ASSERT_TRUE(late);
  EXPECT_EQ(late->status, 409);
}

TEST(Serve, BeyondTheLoopbackATokenIsRequired) {
  ServeSettings settings = settings_for("serve_host");
  settings.host = "0.0.0.0";
  try {
    StudyServer server(settings);
    FAIL() << "started without a token on 0.0.0.0";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--host 0.0.0.0 listens beyond the loopback: give a token"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wbtune::serve
