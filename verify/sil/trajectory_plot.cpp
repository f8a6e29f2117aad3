#include "verify/sil/trajectory_plot.h"

#include <filesystem>

#include "verify/sil/figure_script.h"

namespace flotilla::verify {

Status plot_trajectories(const std::string& dir, const std::string& out, const std::string& title) {
  const std::string poses = dir + "/poses.csv", outcome = dir + "/outcome.csv";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(poses, ec))
    return Status::error(poses + ": cannot read (run flotilla sil with recording first)");
  std::vector<std::string> args{"mission", "--poses", poses, "--title", title, "--out", figure_base(out)};
  if (std::filesystem::is_regular_file(outcome, ec)) args.insert(args.end(), {"--outcome", outcome});
  return run_figure_script(args);
}

}  // namespace flotilla::verify
