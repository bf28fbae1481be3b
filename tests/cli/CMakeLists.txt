# The wbtune executable as a user runs it: bad command lines, SIGKILL/SIGINT and --resume.
wbtune_add_test(test_cli
  SOURCES test_cli_errors.cpp test_kill_and_resume.cpp test_results_safety.cpp test_movie_cli.cpp test_import_urdf_cli.cpp test_parallel_cli.cpp test_serve_cli.cpp test_experience_cli.cpp
  DEPS wbtune_record nlohmann_json::nlohmann_json mujoco::mujoco
  TIMEOUT 300)
target_compile_definitions(test_cli PRIVATE WBTUNE_BINARY="$<TARGET_FILE:wbtune>")
add_dependencies(test_cli wbtune)
