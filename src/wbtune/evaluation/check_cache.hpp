#pragma once
// Instance checks taken from an earlier run instead of being simulated again (--reuse-checks).
// A check depends only on the scenario file, the instance's drawn parameters and the grid
// levels (instance_check.hpp), so its key is those three, the file named by path and by a
// fingerprint of its text: an edited scenario file never reuses an old check. The key is
// written in each instances.jsonl line (check_key) and looked up there by later runs.
// Errors: wbtune::Error naming the earlier file and its line when a line is not a check.
#include "wbtune/evaluation/instance_check.hpp"

#include <map>
#include <string>

namespace wbtune::evaluation {

// FNV-1a (64 bit, lower-case hex) of the file's bytes; an unreadable file has the hash of nothing.
std::string file_fingerprint(const std::string& file);

// The key of a check (record/instance_check_record.hpp).
record::CheckKey check_key(const std::string& scenario_file, const std::string& fingerprint, const InstanceParameters& parameters,
                           int levels);

// The checks of an earlier instances.jsonl by the text of their key; none for an empty file name. Lines
// without a key (written before keys were) and checks that could not run are left out.
// Throws when the file cannot be read or a line is not an instances.jsonl line.
std::map<std::string, InstanceCheck> earlier_checks(const std::string& file);

}  // namespace wbtune::evaluation
