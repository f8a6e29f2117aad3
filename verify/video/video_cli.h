// Entry points of `flotilla video render|analyze`.
// Exit codes: 0 success, 1 failure (bad file, nothing to analyze), 2 usage error. --help prints to stdout.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace flotilla::video {

/// `render RECORDING_DIR --out VIDEO [options]`: `args` excludes the subcommand name.
[[nodiscard]] int run_render(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// `analyze VIDEO --labels ... [options]`: `args` excludes the subcommand name.
[[nodiscard]] int run_analyze(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// Dispatches `render` or `analyze` (args[0]) from one command table; `--help` lists them.
[[nodiscard]] int run_video_command(const std::vector<std::string>& args, std::ostream& out,
                                    std::ostream& err);

}  // namespace flotilla::video
