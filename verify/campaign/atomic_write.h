// Replacing a campaign file whole: readers (a resume, a merge, a report) see the old text or the new one,
// never a half-written file.
#pragma once

#include <string>

#include "kb/status.h"

namespace flotilla::verify {

/// Writes `text` to `path` + ".tmp" and renames it over `path`; fails naming the file and the OS reason.
[[nodiscard]] Status write_file_atomically(const std::string& path, const std::string& text);

}  // namespace flotilla::verify
