# `wbtune serve`: studies over HTTP (cpp-httplib from Debian) for a robot computer that runs its
# own loop: ask for a trial's reference, tell its log.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
wbtune_add_module(serve
  SOURCES remote_executor.cpp study.cpp study_server.cpp
  DEPS wbtune_optim wbtune_execution wbtune_report wbtune_record PkgConfig::CPP_HTTPLIB Threads::Threads nlohmann_json::nlohmann_json)
