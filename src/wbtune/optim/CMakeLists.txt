# Optimisers behind one ask-tell interface (BO, random search, CMA-ES, NLopt's derivative-free
# algorithms) and Algorithm 1 around a scenario. NLopt: see src/wbtune/bo/CMakeLists.txt for
# why either of its CMake targets will do (only the C API is used here).
if(TARGET NLopt::nlopt_cxx)
  set(WBTUNE_OPTIM_NLOPT NLopt::nlopt_cxx)
else()
  set(WBTUNE_OPTIM_NLOPT NLopt::nlopt)
endif()
wbtune_add_module(optim
  SOURCES optimizer.cpp optimizer_registry.cpp cmaes.cpp nlopt_optimizer.cpp trial_score.cpp results_folder.cpp trial_batch.cpp
          run_resume.cpp task_optimization.cpp
  DEPS wbtune_record wbtune_parallel wbtune_scenario wbtune_bo wbtune_cost ${WBTUNE_OPTIM_NLOPT} Threads::Threads nlohmann_json::nlohmann_json)
