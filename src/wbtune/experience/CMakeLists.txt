# experience/: the contextual model of what earlier runs learned, the warm start it gives any
# optimiser, and the SQLite experience store that optimisation runs of one problem append their
# trials to and read earlier runs' trials from (libsqlite3-dev from Debian, through pkg-config).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
wbtune_add_module(experience
  SOURCES
    experience_store.cpp
    contextual_model.cpp
    warm_start_optimizer.cpp
  DEPS wbtune_common wbtune_bo wbtune_optimizers wbtune_record ${WBTUNE_NLOPT} nlohmann_json::nlohmann_json PkgConfig::SQLITE3)
