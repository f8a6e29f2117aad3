#include "verify/campaign/cross_entropy_stage.h"

#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

#include "verify/campaign/danger_score.h"
#include "verify/sil/derived_inputs.h"
#include "verify/sil/trial_setup.h"
#include "verify/stats/cross_entropy.h"

namespace flotilla::verify {
namespace {

// Runs trials `first` .. `first + count - 1` with `jobs` threads; rows come back in index order.
std::vector<TrialRecord> run_batch(const Scenario& scenario, uint64_t seed, uint64_t first, uint64_t count,
                                   const TrialEnvironment& env, unsigned jobs,
                                   const std::atomic<bool>* interrupt) {
  std::vector<TrialRecord> rows(count);
  std::mutex mu;
  uint64_t next = 0;
  auto work = [&] {
    for (;;) {
      uint64_t j = 0;
      {
        std::lock_guard lock(mu);
        if (next >= count || (interrupt != nullptr && interrupt->load())) return;
        j = next++;
      }
      bool cancelled = false;
      rows[j] = run_trial(scenario, seed, first + j, env, interrupt, cancelled);
    }
  };
  std::vector<std::thread> threads;
  for (unsigned i = 0; i < std::max(1u, jobs); ++i) threads.emplace_back(work);
  for (std::thread& t : threads) t.join();
  return rows;
}

}  // namespace

Status run_cross_entropy(const Scenario& scenario, uint64_t seed, const CrossEntropyOptions& options,
                         const std::string& dir, const TrialEnvironment& env, unsigned jobs,
                         const std::atomic<bool>* interrupt,
                         const std::function<void(const CrossEntropyIteration&)>& report, Proposal& out,
                         bool& reached) {
  std::vector<InputSpec> specs;
  if (Status s = scenario_input_specs(scenario, specs); !s.ok()) return s;
  if (specs.empty()) return Status::error("--method importance: the scenario has no random inputs to tilt");
  std::vector<std::string> names;
  for (const InputSpec& s : specs) names.push_back(s.name);
  // The rows carry the derived inputs too (trial_runner.cpp), so the header must name them.
  if (scenario.derived_inputs) {
    for (const std::string& name : derived_input_names()) names.push_back(name);
  }
  const std::string ce_dir = dir + "/ce";
  std::error_code ec;
  std::filesystem::create_directories(ce_dir + "/trials", ec);
  if (ec) return Status::error(ce_dir + ": cannot create: " + ec.message());

  Proposal proposal = nominal_proposal(specs, options.lambda);
  if (options.mixture_components > 0) {
    proposal = with_joint_normals(specs, proposal);
    if (proposal.joint.inputs.empty())
      return Status::error("--ce-mixture: the scenario has no normal(mu, sigma) input to draw jointly");
  }
  reached = false;
  for (unsigned k = 0; k < options.max_iterations && !reached; ++k) {
    TrialEnvironment e = env;
    e.trials_dir = ce_dir + "/trials";
    e.proposal = &proposal;
    const std::vector<TrialRecord> rows =
        run_batch(scenario, seed, cross_entropy_trial(k, 0), options.samples, e, jobs, interrupt);
    if (interrupt != nullptr && interrupt->load()) return Status::error("interrupted");
    if (Status s = write_trials_csv(ce_dir + "/iteration-" + std::to_string(k) + ".csv", names, rows);
        !s.ok())
      return s;
    CrossEntropyIteration it;
    it.index = k;
    std::vector<CeScored> scored;
    for (const TrialRecord& r : rows) {
      if (r.outcome == TrialOutcome::kError) {
        ++it.errors;
        continue;
      }
      if (r.outcome == TrialOutcome::kFailure) ++it.failures;
      CeScored s;
      s.weight = r.weight;
      s.score = danger_score(r, scenario.outcome);
      TrialInputs drawn;
      double weight = 0;
      // The values as drawn (not re-parsed from text): the same draw the trial ran.
      if (Status st = draw_weighted_inputs(scenario, seed, r.trial, proposal, drawn, weight); !st.ok())
        return st;
      for (const auto& [name, v] : drawn.values) s.values.push_back(v);
      scored.push_back(std::move(s));
    }
    if (it.errors * 2 > rows.size()) {
      return Status::error("cross-entropy iteration " + std::to_string(k) + ": " + std::to_string(it.errors) +
                           " of " + std::to_string(rows.size()) + " trials were errors (see " + ce_dir +
                           "/trials)");
    }
    const CeStep step = cross_entropy_step(specs, proposal, scored, options.rho, 1.0, options.smoothing,
                                           std::max<size_t>(1, options.mixture_components));
    it.level = step.level;
    it.elite = step.elite;
    reached = step.reached;
    proposal = step.next;
    if (report) report(it);
  }
  std::ofstream f(dir + "/proposal.txt");
  f << "# fitted by the cross-entropy stage of flotilla verify --method importance ("
    << (reached ? "reached" : "did not reach") << " the failure level)\n"
    << format_proposal(specs, proposal);
  if (!f) return Status::error(dir + "/proposal.txt: cannot write");
  out = proposal;
  return Status();
}

}  // namespace flotilla::verify
