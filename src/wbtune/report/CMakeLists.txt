# Report: figures (gnuplot subprocess), off-screen MuJoCo snapshots (OSMesa) and report.html.
find_package(PNG REQUIRED)
find_library(WBTUNE_OSMESA_LIBRARY NAMES OSMesa REQUIRED)
find_path(WBTUNE_OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)

wbtune_add_module(report
  SOURCES results_reader.cpp csv_table.cpp text_file.cpp png_image.cpp camera_view.cpp
          offscreen_renderer.cpp snapshot_strip.cpp ffmpeg_encoder.cpp movie.cpp gnuplot.cpp surrogate_figure.cpp
          trajectory_figure.cpp cost_figure.cpp html_report.cpp write_report.cpp
  DEPS wbtune_common wbtune_record mujoco::mujoco nlohmann_json::nlohmann_json PNG::PNG ${WBTUNE_OSMESA_LIBRARY})
target_include_directories(wbtune_report PRIVATE ${WBTUNE_OSMESA_INCLUDE_DIR})
