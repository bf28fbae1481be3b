# Optimisers behind one ask-tell interface (BO, random search, CMA-ES, NLopt's derivative-free
# algorithms), each registered once with its identity (name, presets, settings). Below scenario/,
# whose loader checks an optimiser choice through the registry.
wbtune_add_module(optimizers
  SOURCES optimizer_registry.cpp bo_optimizer.cpp random_search.cpp cmaes.cpp nlopt_optimizer.cpp
  DEPS wbtune_bo wbtune_record wbtune_common ${WBTUNE_NLOPT} Threads::Threads nlohmann_json::nlohmann_json)
