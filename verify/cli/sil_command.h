// `flotilla sil` and `flotilla plot`.
#pragma once

#include <string>
#include <vector>

namespace flotilla::verify {

/// flotilla sil SCENARIO [--set k=v]... [--out DIR] [--trial K] [--seed S] [--no-record] [--flotillad PATH].
/// Returns 0 when the mission ran to the end, 1 on a mission error (crash, timeout), 2 on usage/scenario
/// errors.
int run_sil_command(const std::vector<std::string>& args);

/// flotilla plot DIR [--out FILE] [--title TEXT]: FILE.svg and FILE.png (default DIR/mission).
int run_plot_command(const std::vector<std::string>& args);

/// The folder holding this executable (flotillad is looked for next to flotilla).
std::string executable_dir();

}  // namespace flotilla::verify
