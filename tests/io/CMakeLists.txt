# io/: the scratch-folder helper (made fresh, unique, removed or kept, errors naming the parent).
wbtune_add_test(test_io
  SOURCES test_scratch_folder.cpp
  DEPS wbtune_io
  TIMEOUT 60)
