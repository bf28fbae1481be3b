# The records of the sample-efficiency benchmark (record/): instances.jsonl and runs.jsonl
# lines, summary.json, the sweep's work items and the instance parameters they carry.
wbtune_add_test(test_record
  SOURCES benchmark_records_test.cpp
  DEPS wbtune_record
  TIMEOUT 60)
