# Strict file access shared by every module that reads or writes files: the YAML mapping
# reader (file:line:key messages, unknown keys rejected), the checked result file and the
# atomic whole-file replacement (atomic_file.hpp), the JSON-lines log (line_log.hpp), and the one way temporary folders are made
# (scratch_folder.hpp). Below model/, so robot descriptions and scenarios are read by the
# same code.
wbtune_add_module(io
  SOURCES yaml_map.cpp checked_file.cpp line_log.cpp file_hash.cpp atomic_file.cpp scratch_folder.cpp
  DEPS wbtune_common yaml-cpp Eigen3::Eigen)
