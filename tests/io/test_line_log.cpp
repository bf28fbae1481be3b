// io::LineLog (io/line_log.hpp): the kept lines first, then one line per append, each on disk as
// soon as append returns (read back while the log is still open); a symbolic link in its place
// or a folder that cannot hold it is an Error naming the file.
#include "../common/expect_error.hpp"
#include "wbtune/io/line_log.hpp"
#include "wbtune/io/scratch_folder.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace wbtune::io {
namespace {

namespace fs = std::filesystem;

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(LineLog, WritesKeptLinesThenEachAppendAtOnce) {
  const ScratchFolder dir("wbtune-line-log-");
  const fs::path file = dir.path() / "runs.jsonl";
  {
    std::ofstream(file) << "an older run's text\n";
  }
  LineLog log(file.string(), {"{\"trial\":0}", "{\"trial\":1}"});
  EXPECT_EQ(text_of(file), "{\"trial\":0}\n{\"trial\":1}\n");
  log.append("{\"trial\":2}");
  EXPECT_EQ(text_of(file), "{\"trial\":0}\n{\"trial\":1}\n{\"trial\":2}\n");  // before close
  log.close();
  EXPECT_EQ(log.path(), file.string());
}

TEST(LineLog, RefusesALinkAndAMissingFolderNamingTheFile) {
  const ScratchFolder dir("wbtune-line-log-");
  const fs::path target = dir.path() / "elsewhere.jsonl";
  std::ofstream(target) << "keep me\n";
  const fs::path link = dir.path() / "trials.jsonl";
  fs::create_symlink(target, link);
  expect_error_mentioning([&] { LineLog log(link.string()); }, {link.string()});
  EXPECT_EQ(text_of(target), "keep me\n");
  const fs::path missing = dir.path() / "no-such-folder" / "runs.jsonl";
  expect_error_mentioning([&] { LineLog log(missing.string()); }, {missing.string()});
}

}  // namespace
}  // namespace wbtune::io
