# Strict file access shared by every module that reads or writes files: the YAML mapping
# reader (file:line:key messages, unknown keys rejected) and the checked result file. Below
# model/, so robot descriptions and scenarios are read by the same code.
wbtune_add_module(io
  SOURCES yaml_map.cpp checked_file.cpp file_hash.cpp
  DEPS wbtune_common yaml-cpp Eigen3::Eigen)
