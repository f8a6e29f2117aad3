// Tests of the campaign files: trials.csv rows, torn tails, the appender, campaign.json checks, summary.json.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "verify/campaign/campaign_params.h"
#include "verify/campaign/campaign_summary.h"
#include "verify/campaign/flat_json.h"
#include "verify/campaign/shard_merge.h"
#include "verify/campaign/trial_record.h"

namespace flotilla::verify {
namespace {

namespace fs = std::filesystem;

std::string temp_dir(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("flotilla-campaign-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

TrialRecord row(uint64_t trial, TrialOutcome outcome, double x = 1.5) {
  TrialRecord r;
  r.trial = trial;
  r.seed = 7;
  r.inputs = {{"x", std::to_string(x)}, {"mode", "a"}};
  r.outcome = outcome;
  if (outcome == TrialOutcome::kFailure) {
    r.first_failure_s = 12.5;
    r.failure = "collision";
    r.collision_pairs = "vip+p1";
  }
  r.exposed_s = 3;
  r.covered_fraction = 0.9;
  r.max_los_clearance_m = -std::numeric_limits<double>::infinity();
  r.min_separation_m = 2.25;
  r.collisions = 1;
  r.wall_s = 0.5;
  return r;
}

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Tests that a row survives format -> read unchanged, infinities and the empty first_failure_s included.
TEST(TrialRecord, RoundTripsThroughCsv) {
  const std::string dir = temp_dir("roundtrip");
  const std::vector<TrialRecord> rows = {row(0, TrialOutcome::kSuccess), row(1, TrialOutcome::kFailure)};
  ASSERT_TRUE(write_trials_csv(dir + "/trials.csv", {"x", "mode"}, rows).ok());
  TrialTable t;
  ASSERT_TRUE(read_trials_csv(dir + "/trials.csv", t).ok());
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.input_names, (std::vector<std::string>{"x", "mode"}));
  for (size_t i = 0; i < 2; ++i) EXPECT_EQ(format_trial_row(t.rows[i]), format_trial_row(rows[i]));
  EXPECT_FALSE(t.rows[0].first_failure_s.has_value());
  EXPECT_EQ(*t.rows[1].first_failure_s, 12.5);
  EXPECT_EQ(t.rows[1].failure, "collision");
  EXPECT_EQ(t.rows[0].failure, "");
  EXPECT_TRUE(std::isinf(t.rows[1].max_los_clearance_m));
}

// Tests that a last line cut short by a kill is ignored, and that the appender truncates it before appending.
TEST(TrialRecord, TornLastLineIsIgnoredAndTruncated) {
  const std::string dir = temp_dir("torn"), path = dir + "/trials.csv";
  ASSERT_TRUE(write_trials_csv(path, {"x", "mode"}, {row(0, TrialOutcome::kSuccess)}).ok());
  std::ofstream(path, std::ios::app) << "1,7,2.5,a,fail";
  TrialTable t;
  ASSERT_TRUE(read_trials_csv(path, t).ok());
  EXPECT_EQ(t.rows.size(), 1u);
  EXPECT_TRUE(t.torn_tail);
  TrialCsvAppender app;
  ASSERT_TRUE(app.open(path, {"x", "mode"}, t).ok());
  ASSERT_TRUE(app.append(row(1, TrialOutcome::kFailure)).ok());
  TrialTable again;
  ASSERT_TRUE(read_trials_csv(path, again).ok());
  ASSERT_EQ(again.rows.size(), 2u);
  EXPECT_FALSE(again.torn_tail);
  EXPECT_EQ(again.rows[1].outcome, TrialOutcome::kFailure);
}

// Tests that a malformed complete line is an error naming the file, the line and the column.
TEST(TrialRecord, MalformedLineNamesFileLineAndColumn) {
  const std::string dir = temp_dir("malformed"), path = dir + "/trials.csv";
  ASSERT_TRUE(write_trials_csv(path, {"x", "mode"}, {row(0, TrialOutcome::kSuccess)}).ok());
  std::string text = slurp(path);
  text.replace(text.find("success"), 7, "maybe");
  std::ofstream(path) << text;
  TrialTable t;
  Status s = read_trials_csv(path, t);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("trials.csv:2: outcome: \"maybe\""), std::string::npos) << s.message();
}

// Tests that the failure cell holds one of its documented values, or nothing (a success).
TEST(TrialRecord, FailureCellIsPictureOrCollision) {
  const std::string dir = temp_dir("failure_cell"), path = dir + "/trials.csv";
  ASSERT_TRUE(write_trials_csv(path, {"x", "mode"}, {row(0, TrialOutcome::kFailure)}).ok());
  std::string text = slurp(path);
  text.replace(text.find(",collision,"), 11, ",crash,");
  std::ofstream(path) << text;
  TrialTable t;
  Status s = read_trials_csv(path, t);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("trials.csv:2: failure: \"crash\""), std::string::npos) << s.message();
}

// Tests that the trial and seed cells must be plain decimal digits within uint64 and that number cells are
// read whole: fuzz_trials_csv found the seed "7\0\0\0\x06" read as 7 (strtoull stopped at the NUL), and
// strtoull also took " -1" as 2^64-1, "+1" as 1 and an overflow as 2^64-1.
TEST(TrialRecord, IndexAndNumberCellsAreReadWhole) {
  const std::string dir = temp_dir("cells"), path = dir + "/trials.csv";
  ASSERT_TRUE(write_trials_csv(path, {"x", "mode"}, {row(0, TrialOutcome::kSuccess)}).ok());
  const std::string good = slurp(path);
  const size_t row_at = good.find('\n') + 1;
  const std::string rest = good.substr(good.find(",1.5", row_at));  // from the first input on
  const std::pair<std::string, std::string> bad_rows[] = {
      {std::string("0,7\0\0\0\x06", 8), "seed"},
      {" -1,7", "trial"},
      {"+1,7", "trial"},
      {"18446744073709551616,7", "trial"},
      {std::string("1\0x,7", 5), "trial"},
      {"0, 7", "seed"},
  };
  for (const auto& [lead, column] : bad_rows) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << good.substr(0, row_at) + lead + rest;
    TrialTable t;
    const Status s = read_trials_csv(path, t);
    ASSERT_FALSE(s.ok()) << column;
    EXPECT_NE(s.message().find("trials.csv:2: " + column + ":"), std::string::npos) << s.message();
  }
  std::string spaced = good;
  spaced.replace(spaced.find(",3,", row_at), 3, ", 3,");  // exposed_s
  std::ofstream(path, std::ios::binary | std::ios::trunc) << spaced;
  TrialTable t;
  const Status s = read_trials_csv(path, t);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("exposed_s"), std::string::npos) << s.message();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      << good.substr(0, row_at) + "18446744073709551615,7" + rest;
  ASSERT_TRUE(read_trials_csv(path, t).ok());
  EXPECT_EQ(t.rows[0].trial, 18446744073709551615ull);
}

// Tests that the appender refuses a file whose header lists other inputs.
TEST(TrialRecord, AppenderRefusesOtherInputs) {
  const std::string dir = temp_dir("inputs"), path = dir + "/trials.csv";
  ASSERT_TRUE(write_trials_csv(path, {"x", "mode"}, {}).ok());
  TrialTable t;
  ASSERT_TRUE(read_trials_csv(path, t).ok());
  TrialCsvAppender app;
  Status s = app.open(path, {"speed"}, t);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("differ from the scenario's"), std::string::npos) << s.message();
}

// Tests that campaign.json round-trips and that a different seed is refused with a message naming it.
TEST(CampaignParams, MismatchNamesTheField) {
  const std::string dir = temp_dir("params");
  CampaignParams p;
  p.scenario_path = "/x/s.conf";
  p.scenario_hash = "00ff";
  p.sets = {"mission.duration_s=30", "a=\"q\""};
  p.seed = 3;
  p.rule = "fixed 10 confidence 0.95 max 10";
  p.inputs = {"x"};
  ASSERT_TRUE(write_campaign_params(dir, p).ok());
  CampaignParams back;
  bool found = false;
  ASSERT_TRUE(read_campaign_params(dir, back, found).ok());
  ASSERT_TRUE(found);
  EXPECT_TRUE(check_same_campaign(dir, back, p, false).ok());
  EXPECT_EQ(back.sets, p.sets);
  CampaignParams other = p;
  other.seed = 4;
  Status s = check_same_campaign(dir, back, other, false);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("seed was \"3\", this run has \"4\""), std::string::npos) << s.message();
  other = p;
  other.shard = "1/2";
  EXPECT_FALSE(check_same_campaign(dir, back, other, false).ok());
  EXPECT_TRUE(check_same_campaign(dir, back, other, true).ok());
}

// Tests that a bad --shard is refused and a good one selects index % N == I.
TEST(CampaignParams, ShardParsing) {
  Shard s;
  EXPECT_FALSE(parse_shard("2/2", s).ok());
  EXPECT_FALSE(parse_shard("1", s).ok());
  EXPECT_FALSE(parse_shard("-1/2", s).ok());
  ASSERT_TRUE(parse_shard("1/3", s).ok());
  EXPECT_TRUE(s.owns(4));
  EXPECT_FALSE(s.owns(3));
}

// Tests that summary.json holds the documented fields with the right values.
TEST(CampaignSummary, HasTheDocumentedFields) {
  CampaignRule rule;
  rule.rule = FixedCountRule{4};
  rule.max_trials = 4;
  CampaignTracker t(rule);
  for (uint64_t i = 0; i < 4; ++i) t.add(i, i == 2 ? TrialOutcome::kFailure : TrialOutcome::kSuccess);
  CampaignParams p;
  p.rule = rule.describe();
  RunFigures run;
  run.rows = 4;
  run.trials_per_s = 2.5;
  std::map<std::string, FlatJsonValue> m;
  ASSERT_TRUE(parse_flat_json(campaign_summary_json(p, t.state(), rule, run), "summary", m).ok());
  for (const char* k : {"estimate", "clopper_pearson", "wilson", "trials", "failures", "errors", "rule",
                        "decision", "trials_per_s"}) {
    EXPECT_TRUE(m.count(k)) << k;
  }
  EXPECT_DOUBLE_EQ(m["estimate"].number(), 0.25);
  EXPECT_EQ(m["decision"].text, "fixed count reached");
  EXPECT_EQ(m["decided"].text, "true");
  ASSERT_EQ(m["clopper_pearson"].items.size(), 2u);
  EXPECT_LT(std::strtod(m["clopper_pearson"].items[0].c_str(), nullptr), 0.25);
  EXPECT_DOUBLE_EQ(m["trials_per_s"].number(), 2.5);
}

// Tests that a rule description parses back to a rule with the same description.
TEST(RuleDescription, RoundTrips) {
  RuleFlags f;
  f.sprt_theta = 0.2;
  f.indifference = 0.05;
  auto sprt = make_campaign_rule(f);
  ASSERT_TRUE(sprt.ok());
  RuleFlags g;
  g.errors_as_failures = true;
  auto rel = make_campaign_rule(g);
  ASSERT_TRUE(rel.ok());
  for (const CampaignRule& r : {sprt.value(), rel.value()}) {
    CampaignRule back;
    ASSERT_TRUE(parse_rule_description(r.describe(), back).ok()) << r.describe();
    EXPECT_EQ(back.describe(), r.describe());
  }
  CampaignRule bad;
  EXPECT_FALSE(parse_rule_description("sometimes 3", bad).ok());
}

// Tests that conflicting rule flags are refused naming them.
TEST(RuleFlagsTest, ConflictsAreRefused) {
  RuleFlags f;
  f.trials = 10;
  f.sprt_theta = 0.1;
  auto r = make_campaign_rule(f);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("--trials"), std::string::npos);
  RuleFlags e;
  e.epsilon = 0.1;
  EXPECT_FALSE(make_campaign_rule(e).ok());
  e.delta = 0.05;
  auto ok = make_campaign_rule(e);
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok.value().max_trials, 185u);  // ceil(ln(40) / 0.02)
}

}  // namespace
}  // namespace flotilla::verify
