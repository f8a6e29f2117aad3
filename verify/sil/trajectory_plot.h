// `flotilla plot`: an overhead figure of a recorded mission's true trajectories, drawn by
// verify/plot/flotilla_figures.py (matplotlib).
#pragma once

#include <string>

#include "kb/status.h"

namespace flotilla::verify {

/// Draws DIR/poses.csv, with the failure and the predicate's radii from DIR/outcome.csv when present, into
/// `out`.svg and `out`.png (`out` may end in .png or .svg; metre axes at equal aspect, one colour per role,
/// start and end markers, time dots along the tracks, ids in the legend). `title` heads the figure. Fails if
/// DIR/poses.csv is missing or the figure script fails (python3-matplotlib missing, bad rows).
[[nodiscard]] Status plot_trajectories(const std::string& dir, const std::string& out,
                                       const std::string& title);

}  // namespace flotilla::verify
