#include "verify/campaign/campaign_summary.h"

#include <nlohmann/json.hpp>

#include "verify/campaign/atomic_write.h"

namespace flotilla::verify {

CampaignIntervals campaign_intervals(const CampaignState& state, double confidence) {
  CampaignIntervals out;
  if (state.counted == 0) return out;
  auto cp = clopper_pearson_interval(state.failures, state.counted, confidence);
  auto w = wilson_interval(state.failures, state.counted, confidence);
  if (cp.ok()) out.clopper_pearson = cp.value();
  if (w.ok()) out.wilson = w.value();
  out.importance = state.weighted.interval(confidence);
  return out;
}

std::string campaign_summary_json(const CampaignParams& params, const CampaignState& state,
                                  const CampaignRule& rule, const RunFigures& run) {
  const CampaignIntervals iv = campaign_intervals(state, rule.confidence);
  const bool shard = params.shard != "0/1";
  nlohmann::ordered_json w;
  w["scenario"] = params.scenario_path;
  w["seed"] = params.seed;
  w["rule"] = params.rule;
  w["shard"] = params.shard;
  w["decision"] = shard ? std::string("shard: merge the shards to decide") : state.decision();
  w["decided"] = !shard && state.done();
  w["trials"] = state.counted;
  w["failures"] = state.failures;
  w["errors"] = state.errors;
  w["prefix_trials"] = state.prefix_trials;
  w["rows"] = run.rows;
  w["gaps"] = run.gaps;
  w["method"] = std::string(rule.importance ? "importance" : "crude");
  w["estimate"] = state.estimate();
  w["confidence"] = rule.confidence;
  if (rule.importance) {
    // Clopper-Pearson and Wilson count unweighted failures: they say nothing about a weighted estimate.
    w["interval"] = std::vector<double>{iv.importance.lower, iv.importance.upper};
    w["standard_error"] = state.weighted.standard_error();
    w["relative_error"] = state.weighted.relative_error(rule.confidence);
    w["effective_sample_size"] = state.weighted.effective_sample_size();
    w["failure_effective_sample_size"] = state.weighted.failure_effective_sample_size();
  } else {
    w["clopper_pearson"] = std::vector<double>{iv.clopper_pearson.lower, iv.clopper_pearson.upper};
    w["wilson"] = std::vector<double>{iv.wilson.lower, iv.wilson.upper};
  }
  w["sprt_log_likelihood_ratio"] = state.check.log_likelihood_ratio;
  w["trials_run"] = run.trials_run;
  w["wall_s"] = run.wall_s;
  w["trials_per_s"] = run.trials_per_s;
  w["overrun_fraction"] = run.overrun_fraction;
  w["jobs"] = run.jobs;
  return w.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

Status write_campaign_summary(const std::string& dir, const std::string& json) {
  return write_file_atomically(dir + "/summary.json", json);
}

}  // namespace flotilla::verify
