// The first stage of `flotilla verify --method importance`: cross-entropy iterations of real SIL trials
// whose inputs are drawn from the current proposal, each fitting the next proposal to its most dangerous
// trials (danger_score()), until the elite are failures. The second stage (the campaign itself) then draws
// every trial from the fitted proposal and weighs it by its likelihood ratio. docs/VERIFY.md, "Rare
// failures".
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "kb/status.h"
#include "verify/campaign/trial_runner.h"
#include "verify/sil/scenario.h"
#include "verify/stats/proposal.h"

namespace flotilla::verify {

/// The stage's settings (command-line flags --ce-samples, --ce-rho, --ce-iterations).
struct CrossEntropyOptions {
  uint64_t samples = 300;       ///< trials per iteration
  double rho = 0.1;             ///< elite fraction
  unsigned max_iterations = 8;  ///< iterations at most
  double smoothing = 0.7;       ///< weight of the new fit against the previous proposal
  double lambda = 0.1;          ///< weight of the scenario's own distribution in each input's mixture
  /// 0: one independent proposal per input; K >= 1: the normal inputs drawn jointly from K Gaussians
  /// (--ce-mixture K).
  size_t mixture_components = 0;
};

/// What one iteration found.
struct CrossEntropyIteration {
  unsigned index = 0;
  double level = 0;       ///< the danger level its elite reached (1 = failure)
  size_t elite = 0;       ///< trials at or above the level
  uint64_t failures = 0;  ///< failing trials among its samples
  uint64_t errors = 0;    ///< error trials among its samples
};

/// The trial index of sample `j` of iteration `k`: (k + 1) 2^40 + j, far from the estimation trials 0, 1,
/// 2, ..., so the stages never share a trial's noise streams.
inline uint64_t cross_entropy_trial(unsigned k, uint64_t j) {
  return ((uint64_t{k} + 1) << 40) + j;
}

/// Runs the stage for `scenario` and campaign seed `seed` in DIR/ce (iteration K's trials in
/// DIR/ce/iteration-K.csv, trials.csv format) and writes the fitted proposal to DIR/proposal.txt.
/// `jobs` trials run at once; `report` is called after each iteration. When the iterations run out before
/// the level reaches 1 the last proposal is still returned (the estimate stays unbiased; `reached` says
/// so). Fails if the scenario has no random inputs (or, with `mixture_components`, no normal input), on a
/// launcher problem, when more than half of an iteration's trials are errors, or when `interrupt` is set.
[[nodiscard]] Status run_cross_entropy(const Scenario& scenario, uint64_t seed,
                                       const CrossEntropyOptions& options, const std::string& dir,
                                       const TrialEnvironment& env, unsigned jobs,
                                       const std::atomic<bool>* interrupt,
                                       const std::function<void(const CrossEntropyIteration&)>& report,
                                       Proposal& out, bool& reached);

}  // namespace flotilla::verify
