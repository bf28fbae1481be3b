# Algorithm 1 around a scenario: the trial loop, its results folder, batches of trials in
# parallel (their items and results: trial_item.hpp), and --resume. The optimisers themselves
# are the optimizers/ module's.
wbtune_add_module(optim
  SOURCES trial_score.cpp results_folder.cpp trial_item.cpp trial_batch.cpp run_resume.cpp run_output.cpp trial_loop.cpp task_optimization.cpp rollout_task.cpp experience_link.cpp
  DEPS wbtune_record wbtune_parallel wbtune_scenario wbtune_execution wbtune_optimizers wbtune_experience wbtune_cost Threads::Threads nlohmann_json::nlohmann_json)
wbtune_source_dir_for(results_folder.cpp)  # refuses the source tree as a results folder
