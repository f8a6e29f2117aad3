#include "verify/campaign/trial_runner.h"

#include <filesystem>
#include <map>

#include "verify/sil/derived_inputs.h"
#include "verify/sil/fleet_launcher.h"
#include "verify/sil/mission_scoring.h"
#include "verify/sil/trial_setup.h"

namespace flotilla::verify {

void fill_trial_outcome(const MissionResult& result, TrialRecord& r) {
  r.wall_s = result.wall_seconds;
  r.ticks = result.ticks;
  r.overruns = result.overruns;
  if (!result.ok || !result.outcome) {
    r.outcome = TrialOutcome::kError;
    std::string samples;
    for (const auto& [id, n] : result.truth_samples) samples += " " + id + "=" + std::to_string(n);
    r.error = !result.ok
                  ? (result.error.empty() ? std::string("mission did not complete") : result.error)
                  : "no outcome (the scenario needs a vip and a photographer, and enough samples; truth "
                    "samples:" +
                        samples + ")";
    return;
  }
  const algorithms::MissionOutcome& m = *result.outcome;
  r.outcome = m.failed ? TrialOutcome::kFailure : TrialOutcome::kSuccess;
  r.first_failure_s = m.first_failure_s;
  r.failure = algorithms::failure_kind(m);
  r.exposed_s = m.exposed_time_s;
  r.covered_fraction = m.covered_fraction;
  r.max_los_clearance_m = m.max_los_clearance_m;
  r.min_separation_m = m.min_separation_m;
  r.longest_exposure_s = m.longest_exposure_s;
  r.collisions = m.collision_count;
  std::map<std::string, std::string> roles;
  for (const VehicleResult& v : result.vehicles) roles[v.id] = v.role;
  r.collision_pairs = collided_pair_names(roles, m);
  r.digest = result.digest;
}

TrialRecord run_trial(const Scenario& scenario, uint64_t seed, uint64_t trial, const TrialEnvironment& env,
                      const std::atomic<bool>* cancel, bool& cancelled) {
  cancelled = false;
  TrialRecord r;
  r.trial = trial;
  r.seed = seed;
  TrialInputs inputs;
  const Status drawn = env.proposal != nullptr
                           ? draw_weighted_inputs(scenario, seed, trial, *env.proposal, inputs, r.weight)
                           : draw_trial_inputs(scenario, seed, trial, inputs);
  // An error row still has every column (derived ones empty).
  auto blank_derived = [&] {
    if (!scenario.derived_inputs) return;
    for (const std::string& name : derived_input_names()) r.inputs.emplace_back(name, "");
  };
  if (const Status& s = drawn; !s.ok()) {
    for (const auto& [name, spec] : scenario.inputs) r.inputs.emplace_back(name, "");
    blank_derived();
    r.error = "inputs: " + s.message();
    return r;
  }
  for (const auto& [name, v] : inputs.values) r.inputs.emplace_back(name, v.text());
  std::vector<ResolvedVehicle> vehicles;
  if (Status s = resolve_vehicles(scenario, inputs, vehicles); !s.ok()) {
    blank_derived();
    r.error = "vehicles: " + s.message();
    return r;
  }
  if (scenario.derived_inputs) {
    std::vector<std::pair<std::string, std::string>> derived;
    if (Status s = compute_derived_inputs(vehicles, derived); !s.ok()) {
      blank_derived();
      r.error = s.message();
      return r;
    }
    r.inputs.insert(r.inputs.end(), derived.begin(), derived.end());
  }
  const std::string dir = env.trials_dir + "/" + std::to_string(trial);
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);  // a leftover of a killed run
  LaunchOptions options{env.flotillad, dir, /* record = */ false, 0, cancel};
  MissionResult result;
  if (Status s = run_mission(scenario, vehicles, options, result); !s.ok()) {
    r.error = "launcher: " + s.message();
  } else {
    fill_trial_outcome(result, r);
  }
  if (cancel != nullptr && cancel->load()) {
    cancelled = true;
    std::filesystem::remove_all(dir, ec);
    return r;
  }
  if (r.outcome != TrialOutcome::kError && !env.keep_dirs) std::filesystem::remove_all(dir, ec);
  return r;
}

}  // namespace flotilla::verify
