// The paper's derived inputs of a Paparazzi trial (Table II): where the first two protectors stand relative
// to the VIP and the photographer when the photographer is detected. Attribution on these explains a failure
// where the raw inputs (absolute bearings) overfit.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "kb/status.h"
#include "verify/sil/trial_setup.h"

namespace flotilla::verify {

/// The derived input columns, in order: n_p (protectors launched), dist0 and dist1 (P0's and P1's distance
/// from the VIP, m), theta0 and theta1 (degrees in [0, 180] between VIP->Pi and VIP->photographer), side0
/// (P0 left or right of the line from the VIP to the photographer, looking from the VIP).
const std::vector<std::string>& derived_input_names();

/// Computes them from the start positions (sim.start) of `vehicles`. They are the positions at detection in
/// scenarios that detect the photographer from the start, or whose protectors hold until detection
/// (formation idle=hold), as scenarios/paper does. P0, P1 are the first two launched protectors (slots 0 and
/// 1 of a static formation). Fails naming what is missing: no vip or photographer start, fewer than 2
/// protectors, or a photographer on the VIP.
[[nodiscard]] Status compute_derived_inputs(const std::vector<ResolvedVehicle>& vehicles,
                                            std::vector<std::pair<std::string, std::string>>& out);

}  // namespace flotilla::verify
