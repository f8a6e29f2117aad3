#pragma once
// One iteration of the multilevel cross-entropy method for rare events (Rubinstein & Kroese 2004,
// alg. 2.3.1): from samples drawn from the current proposal and their danger scores (failure when score >=
// target), take the level gamma = min(target, the (1 - rho) quantile of the scores), keep the elite samples
// scoring at least gamma, and fit the next proposal to them with their likelihood ratios as weights. Iterate
// until gamma reaches the target: the proposal then puts most of its mass where failures are.

#include <vector>

#include "verify/stats/proposal.h"

namespace flotilla::verify {

/// One sample of an iteration: its inputs, their likelihood ratio f / g under the proposal they were drawn
/// from, and its danger score.
struct CeScored {
  std::vector<InputValue> values;
  double weight = 1.0;
  double score = 0.0;
};

/// What an iteration decided.
struct CeStep {
  double level = 0.0;    ///< gamma
  size_t elite = 0;      ///< samples with score >= gamma
  bool reached = false;  ///< gamma == target: the elite are failures
  Proposal next;         ///< fitted to the elite (smoothed)
};

/// Runs one cross-entropy iteration. `rho` in (0, 1) is the elite fraction (0.1 is usual). With no samples
/// the proposal is returned unchanged. A joint block (proposal.h) is refitted as one unweighted Gaussian
/// below the target and as `mixture_components` Gaussians weighted by likelihood ratio once the level
/// reaches it: an intermediate level only steers the sampling toward failure, and weighting a few dozen
/// elite by f / g lets one of them carry the fit and collapse it (measured in docs/VERIFY.md), while the
/// last fit, which sets the estimate's variance, is the cross-entropy (weighted) one.
CeStep cross_entropy_step(const std::vector<InputSpec>& specs, const Proposal& current,
                          const std::vector<CeScored>& samples, double rho, double target,
                          double smoothing = 0.7, size_t mixture_components = 1);

}  // namespace flotilla::verify
