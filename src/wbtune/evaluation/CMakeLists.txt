# The sample-efficiency evaluation: problem families generated from a seed, their validity
# check, benchmark runs of every optimiser in worker processes or on MPI ranks (parallel/),
# statistics and summary files. The records it writes and reads (instances.jsonl, runs.jsonl,
# summary.json, work items) are record/'s.
wbtune_add_module(evaluation
  SOURCES problem_family.cpp experience_runs.cpp instance_check.cpp box_reflection.cpp benchmark_run.cpp run_statistics.cpp benchmark_statistics.cpp
          optimizer_comparison.cpp summary_files.cpp
          check_cache.cpp sweep_setup.cpp work_items.cpp sweep_workers.cpp sweep_summary.cpp sample_efficiency.cpp
          summary_figures.cpp benchmark_tables.cpp test_function_suite.cpp function_benchmark.cpp
  DEPS wbtune_parallel wbtune_optim wbtune_experience wbtune_optimizers wbtune_scenario wbtune_report wbtune_bo wbtune_record nlohmann_json::nlohmann_json)
wbtune_source_dir_for(problem_family.cpp)  # the shipped scenarios the families are built on
