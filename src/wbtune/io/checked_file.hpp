#pragma once
// A result file written so that nothing is lost silently: opened without following a symbolic
// link (O_NOFOLLOW; a link, a directory or a device in its place is refused), every write and
// the close checked, and a failure reported as an Error naming the file and the system's
// reason ("No space left on device"). `stream()` is an ordinary std::ostream for formatting;
// `failed()` tells at once that a write went wrong, `close()` throws if any did.
#include <memory>
#include <ostream>
#include <string>

namespace wbtune::io {

// What stands at `path` when it is not a regular file, in words ("a directory", "a named pipe
// (FIFO)", "a device", "a socket", or with Describe "a symbolic link"), found without opening
// it; empty for a regular file or nothing at all.
enum class LinkPolicy { Follow, Describe };
std::string file_kind(const std::string& path, LinkPolicy links);

class CheckedFile {
 public:
  enum class Mode {
    Truncate,   // create, or empty an existing regular file
    Exclusive,  // create a new file; an existing one (or a link) is an error
    Append,     // create, or write at the end of an existing regular file
  };
  // Throws Error("PATH: cannot create (reason)") when the file cannot be opened as asked.
  CheckedFile(std::string path, Mode mode);
  CheckedFile(CheckedFile&&) noexcept;
  CheckedFile& operator=(CheckedFile&&) noexcept;
  ~CheckedFile();  // closes without throwing; call close() to learn about errors

  std::ostream& stream();
  // Pushes what is buffered to the system; throws Error naming the file on failure.
  void flush();
  bool failed() const;
  // Flushes and closes; throws Error("PATH: write failed (reason)") when any write or the close failed.
  void close();
  const std::string& path() const;
  // The message close() would throw, or empty.
  std::string error() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace wbtune::io
