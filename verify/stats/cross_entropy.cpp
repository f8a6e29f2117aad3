#include "verify/stats/cross_entropy.h"

#include <algorithm>
#include <cmath>

namespace flotilla::verify {

CeStep cross_entropy_step(const std::vector<InputSpec>& specs, const Proposal& current,
                          const std::vector<CeScored>& samples, double rho, double target, double smoothing,
                          size_t mixture_components) {
  CeStep step;
  step.next = current;
  if (samples.empty()) return step;
  std::vector<double> scores;
  for (const CeScored& s : samples) scores.push_back(s.score);
  std::sort(scores.begin(), scores.end());
  // The (1 - rho) sample quantile: at least ceil(rho n) samples score at or above it.
  const size_t keep =
      std::max<size_t>(1, static_cast<size_t>(std::ceil(rho * static_cast<double>(scores.size()))));
  step.level = std::min(target, scores[scores.size() - keep]);
  step.reached = step.level >= target;
  std::vector<CeSample> elite;
  for (const CeScored& s : samples) {
    if (s.score >= step.level) elite.push_back(CeSample{s.values, s.weight});
  }
  step.elite = elite.size();
  const JointFit joint = step.reached ? JointFit{mixture_components, true} : JointFit{1, false};
  step.next = fit_proposal(specs, current, elite, smoothing, joint);
  return step;
}

}  // namespace flotilla::verify
