// The one-line progress of a running campaign: trials done, trials/s, estimate and interval, and an ETA
// derived from the stopping rule.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "verify/campaign/campaign_runner.h"

namespace flotilla::verify {

/// The trial count (prefix) at which the rule is expected to decide, or nullopt when it cannot be told:
/// fixed: its count; relative error: the n at which the normal-approximation half-width z*sqrt(p(1-p)/n)
/// reaches rel*p and failures reach min_failures (for importance sampling: where the relative error,
/// shrinking as 1/sqrt(n), reaches the target); SPRT: Wald's expected sample size at the current estimate.
/// Capped by max_trials, never below the trials done.
std::optional<double> campaign_target_trials(const CampaignProgress& p, const CampaignRule& rule);

/// Seconds until the rule is expected to decide at the current rate, or nullopt when it cannot be told
/// (no failures yet for a relative-error rule, nothing run yet): campaign_target_trials at this run's rate.
std::optional<double> campaign_eta_s(const CampaignProgress& p, const CampaignRule& rule);

/// A duration as "45s", "2m00s" or "1h05m", rounded to the unit shown (119.6 s is "2m00s", never "1m60s").
std::string format_duration(double seconds);

/// "trials 120/~1500 8% 4.10/s p=0.05 CP[0.031,0.072] ETA 2m10s (prefix 118, 2 running, 0 errors)", fitted
/// into `width` columns (0: no limit) by leaving out, in turn, the detail, the interval and the rate.
std::string format_progress(const CampaignProgress& p, const CampaignRule& rule, size_t width = 0);

}  // namespace flotilla::verify
