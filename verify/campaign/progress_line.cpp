#include "verify/campaign/progress_line.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "verify/stats/special_functions.h"

namespace flotilla::verify {
std::string format_duration(double seconds) {
  char buf[48];
  // Round once, to whole seconds (minutes above an hour), then split: rounding each part apart gave "1m60s".
  const double s = std::isfinite(seconds) ? std::clamp(seconds, 0.0, 1e9) : 0.0;
  const auto total_s = static_cast<long long>(std::llround(s));
  if (total_s < 60) {
    std::snprintf(buf, sizeof(buf), "%llds", total_s);
  } else if (total_s < 3600) {
    std::snprintf(buf, sizeof(buf), "%lldm%02llds", total_s / 60, total_s % 60);
  } else {
    const long long total_m = std::llround(s / 60);
    std::snprintf(buf, sizeof(buf), "%lldh%02lldm", total_m / 60, total_m % 60);
  }
  return buf;
}

std::optional<double> campaign_target_trials(const CampaignProgress& p, const CampaignRule& rule) {
  const double done = static_cast<double>(p.state.prefix_trials);
  double target = static_cast<double>(rule.max_trials);
  const double phat = p.state.estimate();
  if (const auto* r = std::get_if<RelativeErrorRule>(&rule.rule)) {
    if (rule.importance) {
      // The relative error of a weighted estimate shrinks as 1 / sqrt(n).
      const double now = p.state.weighted.relative_error(rule.confidence);
      if (!std::isfinite(now) || p.state.counted == 0) return std::nullopt;
      target = std::min(target, static_cast<double>(p.state.counted) * std::pow(now / r->relative_error, 2));
    } else {
      if (phat <= 0) return std::nullopt;
      const double z = normal_quantile(0.5 + 0.5 * rule.confidence);
      const double n_precision = z * z * (1 - phat) / (r->relative_error * r->relative_error * phat);
      const double n_failures = static_cast<double>(r->min_failures) / phat;
      target = std::min(target, std::max(n_precision, n_failures));
    }
  } else if (const auto* s = std::get_if<SprtRule>(&rule.rule)) {
    // Wald's approximation of the expected sample size at p = phat.
    const double up = std::log(s->p1 / s->p0), down = std::log1p(-s->p1) - std::log1p(-s->p0);
    const double drift = phat * up + (1 - phat) * down;
    const double llr = p.state.check.log_likelihood_ratio;
    if (std::abs(drift) > 1e-12) {
      const double bound = drift > 0 ? s->log_accept_alternative : s->log_accept_null;
      target = std::min(target, done + std::max(0.0, (bound - llr) / drift));
    }
  }
  return std::max(done, target);
}

std::optional<double> campaign_eta_s(const CampaignProgress& p, const CampaignRule& rule) {
  if (p.trials_run == 0 || p.elapsed_s <= 0) return std::nullopt;
  const auto target = campaign_target_trials(p, rule);
  if (!target) return std::nullopt;
  const double rate = static_cast<double>(p.trials_run) / p.elapsed_s;
  return (*target - static_cast<double>(p.state.prefix_trials)) / rate;
}

std::string format_progress(const CampaignProgress& p, const CampaignRule& rule, size_t width) {
  char buf[160];
  const auto target = campaign_target_trials(p, rule);
  const auto eta = campaign_eta_s(p, rule);
  const double done = static_cast<double>(p.state.prefix_trials);
  // Count and share of the expected total ("~": the rule decides at an estimated count).
  std::string count = "trials " + std::to_string(p.rows);
  if (target && *target >= 1) {
    const bool exact =
        std::holds_alternative<FixedCountRule>(rule.rule) || *target >= static_cast<double>(rule.max_trials);
    std::snprintf(buf, sizeof(buf), "/%s%.0f %.0f%%", exact ? "" : "~", *target,
                  std::min(100.0, 100.0 * done / *target));
    count += buf;
  }
  std::snprintf(buf, sizeof(buf), "%.2f/s",
                p.elapsed_s > 0 ? static_cast<double>(p.trials_run) / p.elapsed_s : 0);
  const std::string rate = buf;
  std::snprintf(buf, sizeof(buf), "p=%.4g", p.state.estimate());
  const std::string estimate = buf;
  const CampaignIntervals intervals = campaign_intervals(p.state, rule.confidence);
  const ProportionInterval& ci = intervals.of_estimate(p.state);
  std::snprintf(buf, sizeof(buf), "%s[%.4g,%.4g]", p.state.importance ? "IS" : "CP", ci.lower, ci.upper);
  const std::string interval = buf;
  const std::string end =
      p.state.done() ? p.state.decision() : "ETA " + (eta ? format_duration(*eta) : std::string("?"));
  std::snprintf(buf, sizeof(buf), "(prefix %llu, %u running, %llu errors)",
                static_cast<unsigned long long>(p.state.prefix_trials), p.running,
                static_cast<unsigned long long>(p.state.errors));
  const std::string detail = buf;
  // Widest first; on a narrow terminal drop the detail, then the interval, then the rate, then cut.
  const std::string candidates[] = {
      count + " " + rate + " " + estimate + " " + interval + " " + end + " " + detail,
      count + " " + rate + " " + estimate + " " + interval + " " + end,
      count + " " + rate + " " + estimate + " " + end,
      count + " " + estimate + " " + end,
  };
  for (const std::string& c : candidates) {
    if (width == 0 || c.size() <= width) return c;
  }
  return candidates[3].substr(0, width);
}

}  // namespace flotilla::verify
