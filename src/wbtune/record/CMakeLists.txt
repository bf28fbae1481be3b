# The JSON form of what a run writes and every reader reads back: one trials.jsonl record
# (trial_record.hpp) and typed field access with file/line/field errors (json_fields.hpp).
# Below optim/, evaluation/ and report/ (it needs only wbtune_common and nlohmann-json), so the
# writer and all three readers share it.
wbtune_add_module(record
  SOURCES json_fields.cpp trial_record.cpp
  DEPS wbtune_common nlohmann_json::nlohmann_json)
