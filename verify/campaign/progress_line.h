// The one-line progress of a running campaign: trials done, trials/s, estimate and interval, and an ETA
// derived from the stopping rule.
#pragma once

#include <optional>
#include <string>

#include "verify/campaign/campaign_runner.h"

namespace flotilla::verify {

/// Seconds until the rule is expected to decide at the current rate, or nullopt when it cannot be told
/// (no failures yet for a relative-error rule, nothing run yet). Fixed: the remaining count; relative error:
/// the n at which the normal-approximation half-width z*sqrt(p(1-p)/n) reaches rel*p and failures reach
/// min_failures; SPRT: Wald's expected sample size at the current estimate. Capped by max_trials.
std::optional<double> campaign_eta_s(const CampaignProgress& p, const CampaignRule& rule);

/// A duration as "45s", "2m00s" or "1h05m", rounded to the unit shown (119.6 s is "2m00s", never "1m60s").
std::string format_duration(double seconds);

/// "trials 120 (prefix 118, 2 running) 4.1/s p=0.0500 CP[0.0310,0.0720] ETA 2m10s".
std::string format_progress(const CampaignProgress& p, const CampaignRule& rule);

}  // namespace flotilla::verify
