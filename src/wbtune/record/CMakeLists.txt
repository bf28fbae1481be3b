# The JSON form of what a run writes and every reader reads back, one typed record per file:
# trials.jsonl (trial_record.hpp), summary.json (run_summary.hpp), surrogate.json
# (surrogate_record.hpp), run.json (run_info.hpp), the sample-efficiency benchmark's
# instances.jsonl (instance_check_record.hpp), runs.jsonl (benchmark_run_record.hpp),
# summary.json (benchmark_summary.hpp) and work items (sweep_item.hpp), a benchmark's --json
# line (bench_figures.hpp); typed field access with file/line/field errors and the one JSON
# file writer (json_fields.hpp). Also the JSON forms of the BO engine's settings and saved
# state (bo_settings_json.hpp, bo_state_json.hpp), so that bo/ knows no JSON.
# Above bo/ and below optimizers/, optim/, evaluation/ and report/ (it needs only wbtune_common,
# wbtune_io, wbtune_bo, nlohmann-json and Eigen for an instance check's omega), so the writer
# and every reader share it.
wbtune_add_module(record
  SOURCES json_fields.cpp trial_record.cpp failed_trials.cpp run_summary.cpp surrogate_record.cpp run_info.cpp bench_figures.cpp
          bo_settings_json.cpp bo_state_json.cpp
          instance_parameters.cpp instance_check_record.cpp benchmark_run_record.cpp sweep_item.cpp benchmark_summary.cpp
  DEPS wbtune_common wbtune_io wbtune_bo nlohmann_json::nlohmann_json Eigen3::Eigen)
