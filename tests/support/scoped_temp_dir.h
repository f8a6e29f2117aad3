// ScopedTempDir: a fresh temporary folder (make_temp_dir) removed with everything in it on destruction.
#pragma once

#include <filesystem>
#include <string>

namespace flotilla::testing {

/// Owns /tmp/flotilla-NAME-XXXXXX from make_temp_dir (aborts the run if it cannot be made) and removes it,
/// best effort, when it goes out of scope. @see make_temp_dir for a folder the test keeps.
class ScopedTempDir {
 public:
  explicit ScopedTempDir(const std::string& name);
  ~ScopedTempDir();
  ScopedTempDir(const ScopedTempDir&) = delete;
  ScopedTempDir& operator=(const ScopedTempDir&) = delete;

  /// The folder, without a trailing slash.
  const std::string& path() const { return path_; }
  /// The folder as a filesystem path, to join with `/`.
  std::filesystem::path root() const { return path_; }

 private:
  std::string path_;
};

}  // namespace flotilla::testing
