# io/: the scratch-folder helper (made fresh, unique, removed or kept, errors naming the parent)
# and the JSON-lines log (lines on disk at once, links refused).
wbtune_add_test(test_io
  SOURCES test_scratch_folder.cpp test_line_log.cpp
  DEPS wbtune_io
  TIMEOUT 60)
