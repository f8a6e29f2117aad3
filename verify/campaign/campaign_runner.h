// `flotilla verify`'s engine: runs a campaign's trials N at a time in threads, appends each finished trial
// to DIR/trials.csv at once, resumes from what DIR already holds, and stops when the rule decides over the
// contiguous completed prefix (trials beyond the decision that are still running are cancelled).
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "kb/status.h"
#include "verify/campaign/campaign_params.h"
#include "verify/campaign/campaign_summary.h"
#include "verify/campaign/campaign_tracker.h"
#include "verify/campaign/trial_runner.h"
#include "verify/sil/scenario.h"

namespace flotilla::verify {

/// Everything a campaign run needs.
struct CampaignConfig {
  Scenario scenario;                             ///< loaded, --set applied
  CampaignParams params;                         ///< what identifies the campaign (written to campaign.json)
  CampaignRule rule;                             ///< stopping rule and cap
  Shard shard;                                   ///< which trial indices to run
  unsigned jobs = 1;                             ///< trials in parallel, >= 1
  std::string out_dir;                           ///< DIR
  TrialEnvironment env;                          ///< flotillad path; trials_dir is set to DIR/trials
  const std::atomic<bool>* interrupt = nullptr;  ///< set by SIGINT/SIGTERM: stop, keep what finished
  double progress_period_s = 0.25;               ///< how often `progress` is called
};

/// A snapshot for the progress line.
struct CampaignProgress {
  CampaignState state;      ///< decision state (for a shard: the tally of its rows)
  uint64_t rows = 0;        ///< rows in trials.csv
  uint64_t trials_run = 0;  ///< finished by this invocation
  unsigned running = 0;     ///< trials in flight
  double elapsed_s = 0;     ///< since this invocation started
  bool final = false;       ///< the last call
};

/// What the run ended with.
struct CampaignResult {
  CampaignState state;
  RunFigures run;
  bool interrupted = false;
  bool already_done = false;  ///< DIR held a decided campaign: nothing was run
};

/// Runs (or resumes) the campaign. Fails, before running anything, if DIR cannot be created, campaign.json
/// disagrees with `config.params`, or trials.csv is malformed (except a torn last line), holds a trial
/// index twice or one this shard does not own, or a row whose inputs are not what (seed, index) draws
/// (check_resumed_rows(), FILE:LINE); fails later only if trials.csv cannot be appended to.
[[nodiscard]] Status run_campaign(const CampaignConfig& config,
                                  const std::function<void(const CampaignProgress&)>& progress,
                                  CampaignResult& out);

}  // namespace flotilla::verify
