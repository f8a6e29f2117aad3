// Turns a scenario plus one trial's random inputs into the concrete daemon settings of every vehicle.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "verify/sil/scenario.h"
#include "verify/stats/input_spec.h"
#include "verify/stats/proposal.h"

namespace flotilla::verify {

/// One trial's drawn inputs, in scenario order.
struct TrialInputs {
  uint64_t seed = 0;
  uint64_t trial = 0;
  std::vector<std::pair<std::string, InputValue>> values;
};

/// A vehicle ready to launch: every daemon key final (inputs substituted, start_polar resolved).
struct ResolvedVehicle {
  std::string id;
  std::string role;
  std::map<std::string, std::string> settings;
};

/// Draws every input of `s` for (seed, trial) from the counter-based RNG: the same pair always gives the
/// same values, whatever the job count or order. A spec may use inputs declared before it (uniform(5, ${d})):
/// they are substituted with this trial's values first. Fails naming a bad input spec.
[[nodiscard]] Status draw_trial_inputs(const Scenario& s, uint64_t seed, uint64_t trial, TrialInputs& out);

/// The parsed spec of every input of `s`, in scenario order. Fails naming a bad input spec.
[[nodiscard]] Status scenario_input_specs(const Scenario& s, std::vector<InputSpec>& out);

/// Like draw_trial_inputs(), but from an importance-sampling proposal (verify/stats/proposal.h) fitted to
/// this scenario's inputs; `weight` receives the likelihood ratio f/g of the drawn inputs.
[[nodiscard]] Status draw_weighted_inputs(const Scenario& s, uint64_t seed, uint64_t trial,
                                          const Proposal& proposal, TrialInputs& out, double& weight);

/// The protectors a trial launches: the first mission.protector_count protectors in file order (all when it
/// is unset). Fails naming mission.protector_count when its value is not a count of declared protectors.
[[nodiscard]] Status launched_protectors(const Scenario& s, const TrialInputs& inputs,
                                         std::vector<std::string>& out);

/// Substitutes the inputs (and ${protectors}), resolves start_polar ("REF,BEARING_DEG,DIST_M" from REF's
/// sim.start; bearing CCW from east), and checks every resulting daemon key; drops the protectors not
/// launched. The sim seed of each vehicle is derived from the trial.
[[nodiscard]] Status resolve_vehicles(const Scenario& s, const TrialInputs& inputs,
                                      std::vector<ResolvedVehicle>& out);

}  // namespace flotilla::verify
