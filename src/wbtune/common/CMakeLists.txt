add_library(wbtune_common INTERFACE)
target_include_directories(wbtune_common INTERFACE ${PROJECT_SOURCE_DIR}/src)
