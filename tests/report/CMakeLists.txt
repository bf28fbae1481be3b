wbtune_add_test(test_report
  SOURCES results_fixture.cpp png_image_test.cpp json_and_csv_test.cpp trial_record_test.cpp run_records_test.cpp bench_figures_test.cpp snapshot_test.cpp write_report_test.cpp movie_test.cpp
  DEPS wbtune_report mujoco::mujoco nlohmann_json::nlohmann_json
  TIMEOUT 120)
