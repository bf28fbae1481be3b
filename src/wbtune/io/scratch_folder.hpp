#pragma once
// A scratch folder of one's own, for files that must not outlive their user (worker results,
// a rank's trial logs, a URDF's conversion): made fresh by mkdtemp (PREFIX followed by six
// random characters, mode 0700) under the system's temporary folder
// (std::filesystem::temp_directory_path(): $TMPDIR, else /tmp) or a given parent, and removed
// with everything in it when the object goes, unless release() kept it. Two objects never share
// a folder, not even in processes started at the same moment. The one way src/ makes
// temporary folders.
// A forked child that ends with _exit leaves its parent's folder alone (no destructor runs).
// Errors: the constructor throws wbtune::Error naming the parent folder and the system's
// reason when the folder cannot be made (no such parent, not a folder, not writable), and
// when PREFIX holds a '/'. Removal on destruction is best effort and never throws.
#include <filesystem>
#include <string>

namespace wbtune::io {

class ScratchFolder {
 public:
  // PREFIX + six characters under temp_directory_path(), e.g. "wbtune-workers-" -> /tmp/wbtune-workers-Ab12Cd.
  explicit ScratchFolder(const std::string& prefix);
  // The same under `parent` (which must exist).
  ScratchFolder(const std::string& prefix, const std::filesystem::path& parent);
  ~ScratchFolder();
  ScratchFolder(ScratchFolder&& other) noexcept;  // `other` then owns no folder
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  ScratchFolder& operator=(ScratchFolder&&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // Keeps the folder: it is no longer removed on destruction (e.g. to look at it after a failure).
  const std::filesystem::path& release() {
    keep_ = true;
    return path_;
  }

 private:
  std::filesystem::path path_;
  bool keep_ = false;
};

}  // namespace wbtune::io
