# `wbtune serve` through its HTTP API: a robot loop played by wbtune's own rollout gives the
# in-process trials; the request corpus is refused, each clearly, with nothing lost; a study
# survives a restart; a trial never told times out.
wbtune_add_test(test_serve
  SOURCES test_study_server.cpp
  DEPS wbtune_serve nlohmann_json::nlohmann_json
  TIMEOUT 600)
