// Tests of the campaign's decisions: index-order stopping, shard merging (overlaps, gaps), attribution.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "verify/campaign/attribution.h"
#include "verify/campaign/campaign_params.h"
#include "verify/campaign/campaign_tracker.h"
#include "verify/campaign/progress_line.h"
#include "verify/campaign/shard_merge.h"
#include "verify/stats/counter_rng.h"

namespace flotilla::verify {
namespace {

namespace fs = std::filesystem;

CampaignRule relative_rule(uint64_t max = 100000) {
  RuleFlags f;
  f.rel_error = 0.3;
  f.min_failures = 5;
  f.max_trials = max;
  auto r = make_campaign_rule(f);
  EXPECT_TRUE(r.ok());
  return r.value();
}

// Outcomes with failures at every 4th index and a burst of failures late: order matters for the decision.
TrialOutcome outcome_of(uint64_t i) {
  if (i >= 60 && i < 90) return TrialOutcome::kFailure;
  if (i == 7) return TrialOutcome::kError;
  return i % 4 == 3 ? TrialOutcome::kFailure : TrialOutcome::kSuccess;
}

// Tests that outcomes arriving in any order give the decision of index order, at the same prefix.
TEST(CampaignTracker, DecidesInIndexOrderWhateverTheArrivalOrder) {
  const CampaignRule rule = relative_rule();
  CampaignTracker in_order(rule);
  for (uint64_t i = 0; i < 400 && !in_order.state().done(); ++i) in_order.add(i, outcome_of(i));
  ASSERT_TRUE(in_order.state().check.stopped());
  std::vector<uint64_t> order(400);
  for (uint64_t i = 0; i < 400; ++i) order[i] = i;
  std::mt19937 g(5);
  std::shuffle(order.begin(), order.end(), g);
  CampaignTracker shuffled(rule);
  for (uint64_t i : order) shuffled.add(i, outcome_of(i));
  EXPECT_EQ(shuffled.state().prefix_trials, in_order.state().prefix_trials);
  EXPECT_EQ(shuffled.state().failures, in_order.state().failures);
  EXPECT_EQ(shuffled.state().counted, in_order.state().counted);
  EXPECT_EQ(shuffled.state().errors, 1u);
  EXPECT_EQ(shuffled.state().decision(), in_order.state().decision());
}

// Tests that a missing index stops the decision at the gap, and filling it resumes.
TEST(CampaignTracker, GapHoldsTheDecision) {
  CampaignRule rule;
  rule.rule = FixedCountRule{5};
  rule.max_trials = 5;
  CampaignTracker t(rule);
  for (uint64_t i : {0, 1, 3, 4}) t.add(i, TrialOutcome::kSuccess);
  EXPECT_EQ(t.state().prefix_trials, 2u);
  EXPECT_FALSE(t.state().done());
  EXPECT_FALSE(t.add(1, TrialOutcome::kFailure));  // duplicates are refused
  t.add(2, TrialOutcome::kFailure);
  EXPECT_TRUE(t.state().check.stopped());
  EXPECT_EQ(t.state().failures, 1u);
}

// Tests that the tracker forgets consumed outcomes (memory flat over a long campaign) yet still knows them:
// has() holds, duplicates are refused, only trials beyond a gap stay held.
TEST(CampaignTracker, ForgetsTheConsumedPrefix) {
  CampaignRule rule;
  rule.rule = FixedCountRule{100000};
  rule.max_trials = 100000;
  CampaignTracker t(rule);
  for (uint64_t i = 0; i < 10000; ++i) ASSERT_TRUE(t.add(i, outcome_of(i % 100)));
  EXPECT_EQ(t.state().prefix_trials, 10000u);
  EXPECT_EQ(t.pending(), 0u);
  EXPECT_EQ(t.recorded(), 10000u);
  EXPECT_TRUE(t.has(0));
  EXPECT_TRUE(t.has(9999));
  EXPECT_FALSE(t.has(10000));
  EXPECT_FALSE(t.add(5, TrialOutcome::kSuccess));
  for (uint64_t i : {10002, 10003}) ASSERT_TRUE(t.add(i, TrialOutcome::kSuccess));
  EXPECT_EQ(t.pending(), 2u);  // held until 10000 and 10001 arrive
  EXPECT_EQ(t.recorded(), 10002u);
  ASSERT_TRUE(t.add(10001, TrialOutcome::kSuccess));
  ASSERT_TRUE(t.add(10000, TrialOutcome::kSuccess));
  EXPECT_EQ(t.pending(), 0u);
  EXPECT_EQ(t.state().prefix_trials, 10004u);
}

// Tests that the cap ends an undecided sequential campaign, and that errors count as failures on request.
TEST(CampaignTracker, CapAndErrorsAsFailures) {
  CampaignRule rule = relative_rule(10);
  CampaignTracker t(rule);
  for (uint64_t i = 0; i < 10; ++i) t.add(i, TrialOutcome::kError);
  EXPECT_TRUE(t.state().cap_reached);
  EXPECT_EQ(t.state().counted, 0u);
  EXPECT_EQ(t.state().decision(), "max-trials reached (undecided)");
  rule.errors_as_failures = true;
  CampaignTracker e(rule);
  for (uint64_t i = 0; i < 10; ++i) e.add(i, TrialOutcome::kError);
  EXPECT_TRUE(e.state().check.stopped());  // 5 of 5 failures already meet +-30 %
  EXPECT_EQ(e.state().failures, e.state().counted);
  EXPECT_EQ(e.state().errors, e.state().counted);
}

// A shard folder with rows `trials` (outcome from outcome_of unless overridden).
std::string make_shard(const std::string& name, const std::string& shard, const std::vector<uint64_t>& trials,
                       uint64_t flipped = UINT64_MAX) {
  const fs::path dir =
      fs::temp_directory_path() / ("flotilla-merge-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  CampaignParams p;
  p.scenario_path = "/s.conf";
  p.scenario_hash = "1";
  p.rule = "fixed 12 confidence 0.95 max 12";
  p.shard = shard;
  p.inputs = {"x"};
  EXPECT_TRUE(write_campaign_params(dir.string(), p).ok());
  std::vector<TrialRecord> rows;
  for (uint64_t i : trials) {
    TrialRecord r;
    r.trial = i;
    r.inputs = {{"x", std::to_string(i)}};
    r.outcome = i == flipped ? TrialOutcome::kSuccess : outcome_of(i);
    r.wall_s = static_cast<double>(i);
    rows.push_back(r);
  }
  EXPECT_TRUE(write_trials_csv((dir / "trials.csv").string(), {"x"}, rows).ok());
  return dir.string();
}

// Tests that two disjoint shards merge into every index in order, and decide.
TEST(ShardMerge, DisjointShardsMerge) {
  const std::string a = make_shard("a", "0/2", {0, 2, 4, 6, 8, 10}),
                    b = make_shard("b", "1/2", {1, 3, 5, 7, 9, 11});
  MergedTrials m;
  ASSERT_TRUE(merge_shards({a, b}, m).ok());
  ASSERT_EQ(m.rows.size(), 12u);
  for (uint64_t i = 0; i < 12; ++i) EXPECT_EQ(m.rows[i].trial, i);
  EXPECT_TRUE(m.gaps.empty());
  EXPECT_EQ(m.params.shard, "0/1");
  CampaignRule rule;
  ASSERT_TRUE(parse_rule_description(m.params.rule, rule).ok());
  const CampaignState st = decide(m.rows, rule);
  EXPECT_TRUE(st.check.stopped());  // 12 indices, trial 7 an error: 11 counted
  EXPECT_EQ(st.counted, 11u);
}

// Tests that the same index twice with different results is an overlap error listing it, while an identical
// repeat (another wall time only) is accepted as a duplicate.
TEST(ShardMerge, DetectsOverlap) {
  const std::string a = make_shard("oa", "0/2", {0, 2, 3}),
                    b = make_shard("ob", "1/2", {1, 3}, /* flipped = */ 3);
  MergedTrials m;
  Status s = merge_shards({a, b}, m);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("appear twice with different results"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find(": 3"), std::string::npos) << s.message();
  const std::string c = make_shard("oc", "1/2", {1, 2});
  ASSERT_TRUE(merge_shards({a, c}, m).ok());
  EXPECT_EQ(m.duplicates, 1u);
}

// Tests that missing indices are reported as gaps and hold the decision.
TEST(ShardMerge, DetectsGaps) {
  const std::string a = make_shard("ga", "0/2", {0, 2, 4, 6, 8, 10}),
                    b = make_shard("gb", "1/2", {1, 5, 9, 11});
  MergedTrials m;
  ASSERT_TRUE(merge_shards({a, b}, m).ok());
  EXPECT_EQ(m.gaps, (std::vector<uint64_t>{3, 7}));
  CampaignRule rule;
  ASSERT_TRUE(parse_rule_description(m.params.rule, rule).ok());
  const CampaignState st = decide(m.rows, rule);
  EXPECT_EQ(st.prefix_trials, 3u);
  EXPECT_FALSE(st.done());
}

// Tests that shards of different campaigns are refused.
TEST(ShardMerge, RefusesDifferentCampaigns) {
  const std::string a = make_shard("da", "0/2", {0});
  const std::string b = make_shard("db", "1/2", {1});
  CampaignParams p;
  bool found = false;
  ASSERT_TRUE(read_campaign_params(b, p, found).ok());
  p.seed = 99;
  ASSERT_TRUE(write_campaign_params(b, p).ok());
  MergedTrials m;
  Status s = merge_shards({a, b}, m);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("seed"), std::string::npos) << s.message();
}

// Tests that attribution recovers a known effect: failure odds rise with x (true log-odds 2x - 1), z is noise
// and a categorical input has no effect.
TEST(Attribution, RecoversAKnownEffect) {
  CounterRng rng(11);
  TrialTable t;
  t.input_names = {"x", "z", "mode"};
  for (uint64_t i = 0; i < 600; ++i) {
    const double x = rng.uniform01(i, 0) * 2 - 1, z = rng.uniform01(i, 1) * 2 - 1;
    const double p = 1 / (1 + std::exp(-(2 * 2 * x - 1)));
    TrialRecord r;
    r.trial = i;
    r.inputs = {{"x", std::to_string(x)}, {"z", std::to_string(z)}, {"mode", i % 2 ? "a" : "b"}};
    r.outcome = rng.uniform01(i, 2) < p ? TrialOutcome::kFailure : TrialOutcome::kSuccess;
    t.rows.push_back(r);
  }
  t.rows[5].outcome = TrialOutcome::kError;  // left out
  AttributionResult a;
  ASSERT_TRUE(attribute_failures(t, AttributionOptions{}, a).ok());
  EXPECT_EQ(a.rows, 599u);
  const auto x = std::find(a.fit.names.begin(), a.fit.names.end(), "x");
  ASSERT_NE(x, a.fit.names.end());
  const auto k = static_cast<Eigen::Index>(x - a.fit.names.begin());
  EXPECT_GT(a.fit.coefficients(k), 0);
  EXPECT_LT(a.fit.p_values(k), 1e-6);
  const auto z = std::find(a.fit.names.begin(), a.fit.names.end(), "z");
  if (z != a.fit.names.end()) {
    EXPECT_GT(a.fit.p_values(z - a.fit.names.begin()), 1e-3);  // noise, if kept
  }
  EXPECT_GT(a.in_sample_auc, 0.75);
  ASSERT_TRUE(a.cv_auc.has_value());
  EXPECT_GT(*a.cv_auc, 0.7);
  EXPECT_NE(attribution_csv(a).find("term,beta,se,z,p,ci_low,ci_high\n"), std::string::npos);
}

// A campaign whose failures depend on x only (log-odds 4x - 1), with `noise` further pure-noise inputs.
TrialTable effect_of_x(uint64_t trials, size_t noise) {
  CounterRng rng(17);
  TrialTable t;
  t.input_names = {"x"};
  for (size_t j = 0; j < noise; ++j) t.input_names.push_back("n" + std::to_string(j));
  for (uint64_t i = 0; i < trials; ++i) {
    TrialRecord r;
    r.trial = i;
    const double x = rng.uniform01(i, 0) * 2 - 1;
    r.inputs = {{"x", std::to_string(x)}};
    for (size_t j = 0; j < noise; ++j)
      r.inputs.emplace_back(t.input_names[j + 1],
                            std::to_string(rng.uniform01(i, static_cast<uint32_t>(j + 1))));
    r.outcome = rng.uniform01(i, 99) < 1 / (1 + std::exp(-(4 * x - 1))) ? TrialOutcome::kFailure
                                                                        : TrialOutcome::kSuccess;
    t.rows.push_back(r);
  }
  return t;
}

// Tests that with fewer trials than second-order terms the message offers --main-effects, and that the
// main-effects model (const + one term per input, no squares or products) then fits; `*` follows --threshold.
TEST(Attribution, FewTrialsOfferMainEffects) {
  const TrialTable t = effect_of_x(12, 3);  // 4 inputs: 15 second-order terms, 5 main-effect ones
  AttributionResult r;
  Status s = attribute_failures(t, AttributionOptions{}, r);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("12 trials are too few for the 15 terms"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("--main-effects, 5 terms"), std::string::npos) << s.message();
  AttributionOptions mains;
  mains.main_effects = true;
  mains.full = true;
  mains.threshold = 1e-300;  // nothing is that significant: no term may carry a star
  ASSERT_TRUE(attribute_failures(t, mains, r).ok());
  EXPECT_EQ(r.fit.names, (std::vector<std::string>{"const", "x", "n0", "n1", "n2"}));
  EXPECT_EQ(r.df_model, 4u);
  EXPECT_EQ(r.df_resid, 7u);
  const std::string text = attribution_text(r);
  EXPECT_EQ(text.find(" *\n"), std::string::npos) << text;
  EXPECT_NE(text.find("* p < 1e-300"), std::string::npos) << text;
}

// Tests --inputs: only the named columns enter the model; an unknown name is refused naming it.
TEST(Attribution, UsesOnlyTheNamedInputs) {
  const TrialTable t = effect_of_x(400, 2);
  AttributionOptions only_noise;
  only_noise.inputs = {"n0"};
  only_noise.full = true;
  AttributionResult a;
  ASSERT_TRUE(attribute_failures(t, only_noise, a).ok());
  for (const std::string& name : a.fit.names) EXPECT_EQ(name.find('x'), std::string::npos) << name;
  AttributionOptions unknown;
  unknown.inputs = {"x", "theta9"};
  const Status s = attribute_failures(t, unknown, a);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("theta9"), std::string::npos) << s.message();
}

// Tests the trust guard: a full model of many noise inputs on few trials is flagged (few events per term,
// in-sample AUC far above the cross-validated one); the true one-input model on many trials is not.
TEST(Attribution, SaysWhenAFitIsNotToBeTrusted) {
  AttributionOptions full;
  full.full = true;
  AttributionResult overfit;
  ASSERT_TRUE(attribute_failures(effect_of_x(80, 5), full, overfit).ok());
  EXPECT_FALSE(overfit.distrust.empty());
  EXPECT_NE(attribution_text(overfit).find("NOT TO BE TRUSTED"), std::string::npos);
  AttributionOptions x_only;
  x_only.inputs = {"x"};
  AttributionResult sound;
  ASSERT_TRUE(attribute_failures(effect_of_x(1000, 0), x_only, sound).ok());
  EXPECT_TRUE(sound.distrust.empty()) << sound.distrust.front();
}

// Tests values a campaign never writes, as in a trials.csv edited or written by other tools: each gets one
// error naming the trial, the input and the value; a choice input mixing numbers and labels still fits.
TEST(Attribution, RefusesInputValuesNoCampaignWrites) {
  const TrialTable clean = effect_of_x(400, 1);
  const auto with_value = [&](const std::string& value) {
    TrialTable t = clean;
    t.rows[7].inputs[0].second = value;
    return t;
  };
  AttributionOptions full;
  full.full = true;
  AttributionResult a;
  for (const std::string bad : {"nan", "inf", "-inf", ""}) {
    const Status s = attribute_failures(with_value(bad), full, a);
    ASSERT_FALSE(s.ok()) << bad;
    EXPECT_EQ(s.message(), "trial 7: input x is \"" + bad + "\", not a finite number");
  }
  Status s = attribute_failures(with_value("abc"), full, a);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "trial 7: input x is \"abc\", not a number, where 399 other trials have numbers");
  s = attribute_failures(with_value("1e308"), full, a);  // finite, but its square is not
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "trial 7: input x is 1e308, too large to fit");
  // choice(1, 2, many): numbers and a label, three levels, is a categorical input.
  TrialTable choice = clean;
  choice.input_names[1] = "crew";
  for (size_t i = 0; i < choice.rows.size(); ++i) {
    choice.rows[i].inputs[1] = {"crew", i % 3 == 0 ? "many" : std::to_string(1 + i % 3)};
  }
  ASSERT_TRUE(attribute_failures(choice, full, a).ok());
  EXPECT_NE(std::find(a.fit.names.begin(), a.fit.names.end(), "crew=many"), a.fit.names.end())
      << attribution_text(a);
}

// Tests the progress line's durations: rounded once, so 119.6 s is 2m00s (it printed 1m60s).
TEST(ProgressLine, DurationsRoundBeforeSplitting) {
  EXPECT_EQ(format_duration(0.4), "0s");
  EXPECT_EQ(format_duration(59.6), "1m00s");
  EXPECT_EQ(format_duration(119.6), "2m00s");
  EXPECT_EQ(format_duration(3599.7), "1h00m");
  EXPECT_EQ(format_duration(3600 + 59 * 60 + 50), "2h00m");
  EXPECT_EQ(format_duration(-3), "0s");
}

// Tests the progress line: N of the total with a percentage, rate, estimate with interval and ETA, and that
// it fits a narrow terminal by leaving parts out rather than wrapping.
TEST(ProgressLine, ShowsTheTotalAndFitsTheWidth) {
  CampaignRule rule;
  rule.rule = FixedCountRule{100};
  rule.max_trials = 100;
  CampaignTracker t(rule);
  for (uint64_t i = 0; i < 40; ++i) t.add(i, i % 10 == 0 ? TrialOutcome::kFailure : TrialOutcome::kSuccess);
  CampaignProgress p;
  p.state = t.state();
  p.rows = 40;
  p.trials_run = 40;
  p.running = 2;
  p.elapsed_s = 10;
  const std::string wide = format_progress(p, rule);
  EXPECT_TRUE(wide.starts_with("trials 40/100 40% 4.00/s p=0.1 CP[0.02")) << wide;  // CP [0.028, 0.237]
  EXPECT_NE(wide.find(",0.23"), std::string::npos) << wide;
  EXPECT_NE(wide.find("ETA 15s (prefix 40, 2 running, 0 errors)"), std::string::npos) << wide;
  for (size_t width : {size_t{80}, size_t{60}, size_t{40}, size_t{20}}) {
    const std::string line = format_progress(p, rule, width);
    EXPECT_LE(line.size(), width) << line;
    EXPECT_TRUE(line.starts_with("trials 40/100")) << line;
  }
  EXPECT_NE(format_progress(p, rule, 40).find("ETA 15s"), std::string::npos);
}

// Tests that attribution refuses a campaign with a single outcome class.
TEST(Attribution, NeedsBothOutcomes) {
  TrialTable t;
  t.input_names = {"x"};
  for (uint64_t i = 0; i < 10; ++i) {
    TrialRecord r;
    r.trial = i;
    r.inputs = {{"x", std::to_string(i)}};
    r.outcome = TrialOutcome::kSuccess;
    t.rows.push_back(r);
  }
  AttributionResult a;
  Status s = attribute_failures(t, AttributionOptions{}, a);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("needs both outcomes"), std::string::npos);
}

}  // namespace
}  // namespace flotilla::verify
