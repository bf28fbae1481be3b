# Worker processes: results of every job, crashes confined to their job, item order, the text
# form of a result.
wbtune_add_test(test_parallel
  SOURCES test_process_pool.cpp
  DEPS wbtune_parallel
  TIMEOUT 300)
