// Helpers the end-to-end suites share: a fresh temporary folder, a file's whole text, a shell command's
// output and exit code.
#pragma once

#include <string>

namespace flotilla::testing {

/// A new, empty, unique folder /tmp/flotilla-NAME-XXXXXX (mkdtemp); aborts the test run if it cannot be made.
std::string make_temp_dir(const std::string& name);

/// The whole content of `path` (binary), "" when it cannot be read.
std::string file_text(const std::string& path);

/// Runs `command` with /bin/sh, stderr merged into stdout; returns the output and sets `*exit_code`.
std::string run_shell(const std::string& command, int* exit_code);

}  // namespace flotilla::testing
