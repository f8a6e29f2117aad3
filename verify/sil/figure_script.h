// Runs verify/plot/flotilla_figures.py, the matplotlib script that draws every figure of `flotilla plot` and
// `flotilla report` from the CSV files the C++ tools write (docs/VERIFY.md, "Figures").
#pragma once

#include <string>
#include <vector>

#include "kb/status.h"

namespace flotilla::verify {

/// The script: $FLOTILLA_PLOT_SCRIPT when set, else verify/plot/flotilla_figures.py of the source tree this
/// binary was built from.
std::string figure_script_path();

/// The interpreter: $FLOTILLA_PYTHON when set, else /usr/bin/python3 (Debian's, where python3-matplotlib
/// installs; a python3 earlier on PATH, e.g. pyenv's, may lack it).
std::string figure_python_path();

/// Runs `python figure_script_path() args...` (posix_spawn, no shell) and waits for it. Each figure it draws
/// is written as OUT.svg and OUT.png. Fails with one line naming what to install when python3 or matplotlib
/// is missing, and with the script's own last line of output when it rejects its input.
[[nodiscard]] Status run_figure_script(const std::vector<std::string>& args);

/// `path` without a trailing ".png" or ".svg": the OUT the script takes.
std::string figure_base(const std::string& path);

}  // namespace flotilla::verify
