// flotilla: the host-side tool. One command table feeds dispatch and help (Redis habit).
#include <array>
#include <cstdio>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "flotilla/version.h"
#include "verify/cli/campaign_commands.h"
#include "verify/cli/sil_command.h"
#include "verify/video/video_cli.h"

namespace {

int run_video(const std::vector<std::string>& args) {
  return flotilla::video::run_video_command(args, std::cout, std::cerr);
}

struct Command {
  std::string_view name;
  std::string_view summary;
  int (*run)(const std::vector<std::string>& args);
};

constexpr std::array kCommands = {
    Command{"sil", "run a scenario's vehicles as SIL flotillad processes and record the mission",
            &flotilla::verify::run_sil_command},
    Command{"plot", "draw a recorded mission's trajectories to a PNG", &flotilla::verify::run_plot_command},
    Command{"verify", "run or resume a statistical model-checking campaign over a scenario's random inputs",
            &flotilla::verify::run_verify_command},
    Command{"merge", "combine the trials of a campaign's shards and decide over the merged prefix",
            &flotilla::verify::run_merge_command},
    Command{"attribute", "logistic regression of a campaign's failures on its inputs (input attribution)",
            &flotilla::verify::run_attribute_command},
    Command{"report", "write a Markdown report with figures for one or more campaigns",
            &flotilla::verify::run_report_command},
    Command{"video",
            "render a recorded mission as overhead video, or analyze a video's line-of-sight coverage",
            &run_video},
};

// getopt_long's second spelling: "--name=value" is "--name" "value" for every command. Only words that start
// with "--" are split, so values such as `--set key=value` are left alone.
std::vector<std::string> split_long_options(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (const std::string& a : args) {
    const size_t eq = a.find('=');
    if (a.starts_with("--") && eq != std::string::npos && eq > 2) {
      out.push_back(a.substr(0, eq));
      out.push_back(a.substr(eq + 1));
    } else {
      out.push_back(a);
    }
  }
  return out;
}

void usage(FILE* out) {
  std::fputs(
      "usage: flotilla COMMAND [ARGS...]   (flotilla COMMAND --help for details; --opt=value or --opt "
      "value)\n"
      "       flotilla --version\n\ncommands:\n",
      out);
  for (const Command& c : kCommands) {
    std::fprintf(out, "  %-10s %s\n", std::string(c.name).c_str(), std::string(c.summary).c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(stderr);
    return 2;
  }
  const std::string_view name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    usage(stdout);
    return 0;
  }
  if (name == "--version" || name == "-V") {
    std::printf("flotilla %s\n", flotilla::kVersion);
    return 0;
  }
  const std::vector<std::string> args = split_long_options({argv + 2, argv + argc});
  for (const Command& c : kCommands) {
    if (c.name == name) return c.run(args);
  }
  std::fprintf(stderr, "flotilla: unknown command '%s'\n", argv[1]);
  usage(stderr);
  return 2;
}
