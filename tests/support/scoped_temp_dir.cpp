#include "tests/support/scoped_temp_dir.h"

#include <system_error>

#include "tests/support/test_files.h"

namespace flotilla::testing {

ScopedTempDir::ScopedTempDir(const std::string& name) : path_(make_temp_dir(name)) {}

ScopedTempDir::~ScopedTempDir() {
  std::error_code ec;  // best effort: a failed clean-up is not what any test checks
  std::filesystem::remove_all(path_, ec);
}

}  // namespace flotilla::testing
