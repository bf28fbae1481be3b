#pragma once
// A whole file replaced at once: the contents are written to PATH.tmp (a new file; a link or
// anything else in its place is removed, never followed) through CheckedFile, so every write
// and the close are checked, then renamed over PATH. A reader never sees a half-written file,
// and a failure is an Error naming the file and the system's reason. The one way results
// files that are rewritten whole (summary.json, surrogate.json, run.json) are written
// (record/json_fields.hpp write_json_file).
#include <string>
#include <string_view>

namespace wbtune::io {

// Throws Error("PATH: cannot write the file (...)") when a directory stands at PATH, when
// PATH.tmp cannot be created or written, or when the rename fails (PATH.tmp is removed then).
void write_file_atomically(const std::string& path, std::string_view contents);

}  // namespace wbtune::io
