// TempTree: a temporary directory removed at destruction, with helpers to shape it like sysfs.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/scoped_temp_dir.h"

namespace flotilla::hal::navio2::testing {

class TempTree {
 public:
  const std::filesystem::path& root() const { return root_; }

  void write(const std::filesystem::path& relative, const std::string& text) const {
    std::filesystem::create_directories((root_ / relative).parent_path());
    std::ofstream(root_ / relative) << text;
  }
  std::string read(const std::filesystem::path& relative) const {
    std::ifstream in(root_ / relative);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

 private:
  flotilla::testing::ScopedTempDir dir_{"sysfs"};
  std::filesystem::path root_ = dir_.root();
};

}  // namespace flotilla::hal::navio2::testing
