// Tests of the campaign files: trials.csv rows, torn tails, the appender, campaign.json checks, summary.json.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/support/test_files.h"
#include "verify/campaign/campaign_params.h"
#include "verify/campaign/campaign_summary.h"
#include "verify/campaign/directory_lock.h"
#include "verify/campaign/shard_merge.h"
#include "verify/campaign/trial_record.h"

namespace flotilla::verify {
namespace {

namespace fs = std::filesystem;

std::string temp_dir(const std::string& name) {
  return flotilla::testing::make_temp_dir("campaign-" + name);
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

using flotilla::testing::file_text;

// Tests DirectoryLock: a second lock on a held folder is refused naming the folder and the holder's pid (also
// from this process: flock locks open files, not processes), and the folder is free again once the holder is
// gone; a folder that does not exist is named with the lock file.
TEST(DirectoryLock, ASecondLockOnAHeldFolderIsRefused) {
  const std::string dir = temp_dir("lock");
  {
    DirectoryLock first;
    ASSERT_TRUE(DirectoryLock::acquire(dir, first).ok());
    EXPECT_TRUE(first.held());
    DirectoryLock second;
    const Status s = DirectoryLock::acquire(dir, second);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.message(), dir + " is in use by another campaign (pid " + std::to_string(::getpid()) +
                               "): let it finish, stop it, or choose another --out");
    EXPECT_FALSE(second.held());
    DirectoryLock moved = std::move(first);  // the lock moves with the object
    EXPECT_FALSE(DirectoryLock::acquire(dir, second).ok());
  }
  DirectoryLock again;
  EXPECT_TRUE(DirectoryLock::acquire(dir, again).ok());
  const Status missing = DirectoryLock::acquire(dir + "/nope", again);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find(dir + "/nope/.lock: cannot open"), std::string::npos) << missing.message();
  EXPECT_TRUE(again.held());  // a failed acquire leaves the lock it was given alone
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

// Tests that text cells holding commas, quotes and newlines (an error message, a categorical input) come back
// unchanged: the cells are CSV-quoted (kb/csv.h); they used to be rewritten with ';' for ',' and newlines.
TEST(TrialRecord, TextCellsWithCommasAndNewlinesRoundTrip) {
  const std::string dir = temp_dir("quoted"), path = dir + "/trials.csv";
  TrialRecord r = row(0, TrialOutcome::kError);
  r.inputs[1].second = "arc,\"wide\"";
  r.error = "vehicle p1: exit 2, stderr:\nbad config";
  ASSERT_TRUE(write_trials_csv(path, {"x", "mode"}, {r, row(1, TrialOutcome::kSuccess)}).ok());
  TrialTable t;
  ASSERT_TRUE(read_trials_csv(path, t).ok());
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0].inputs[1].second, r.inputs[1].second);
  EXPECT_EQ(t.rows[0].error, r.error);
  EXPECT_EQ(t.rows[1].trial, 1u);
  std::ofstream(path, std::ios::app) << "2,7,1.5,\"a\nb";  // torn inside a quoted cell
  ASSERT_TRUE(read_trials_csv(path, t).ok());
  EXPECT_TRUE(t.torn_tail);
  EXPECT_EQ(t.rows.size(), 2u);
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
  std::string text = file_text(path);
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
  std::string text = file_text(path);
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
  const std::string good = file_text(path);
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

// Tests that text which needs escaping (quotes, CR, tab, non-ASCII) comes back from campaign.json unchanged,
// and that the file is JSON a standard parser reads.
TEST(CampaignParams, EscapedTextRoundTrips) {
  const std::string dir = temp_dir("params-escape");
  CampaignParams p;
  p.scenario_path = "/x/caf\xc3\xa9 \"s\".conf";
  p.scenario_hash = "00ff";
  p.sets = {"a=line1\r\nline2", "b=\ttab\\"};
  p.rule = "fixed 10";
  p.inputs = {"x"};
  ASSERT_TRUE(write_campaign_params(dir, p).ok());
  CampaignParams back;
  bool found = false;
  ASSERT_TRUE(read_campaign_params(dir, back, found).ok());
  EXPECT_EQ(back.scenario_path, p.scenario_path);
  EXPECT_EQ(back.sets, p.sets);
  std::ifstream f(dir + "/campaign.json");
  EXPECT_FALSE(nlohmann::json::parse(f, nullptr, false).is_discarded());
}

// Tests that a campaign.json that is not valid JSON, or holds a field of the wrong type, is refused with a
// message naming the file (the hand-written reader it replaced accepted `tru` and trailing commas); so is a
// format other than 1 (another version's file).
TEST(CampaignParams, MalformedFileIsRefused) {
  const std::string dir = temp_dir("params-bad");
  const std::string good =
      R"({"scenario": "/s.conf", "scenario_hash": "0", "sets": [], "seed": 1, "rule": "r", "shard": "0/1", )"
      R"("inputs": []})";
  const std::pair<std::string, std::string> cases[] = {
      {R"({"scenario": tru})", "not a JSON object"},
      {good.substr(0, good.size() - 1) + ",}", "not a JSON object"},
      {R"({"scenario": "/s.conf"})", "missing \"scenario_hash\""},
      {std::string(good).replace(good.find("\"seed\": 1"), 9, "\"seed\": -1"), "\"seed\" is not"},
      {std::string(good).replace(good.find("\"sets\": []"), 10, "\"sets\": [1]"), "\"sets\" holds"},
      {"{\"format\": 2, " + good.substr(1), "\"format\" is 2; this flotilla reads format 1"},
  };
  CampaignParams back;
  bool found = false;
  std::ofstream(dir + "/campaign.json") << good;
  ASSERT_TRUE(read_campaign_params(dir, back, found).ok());
  std::ofstream(dir + "/campaign.json") << "{\"format\": 1, " + good.substr(1);
  ASSERT_TRUE(read_campaign_params(dir, back, found).ok());
  for (const auto& [text, why] : cases) {
    std::ofstream(dir + "/campaign.json") << text;
    Status s = read_campaign_params(dir, back, found);
    ASSERT_FALSE(s.ok()) << text;
    EXPECT_NE(s.message().find("campaign.json: " + why), std::string::npos) << s.message();
  }
}

// Tests that a bad --shard is refused and a good one selects index % N == I.
TEST(CampaignParams, ShardParsing) {
  Shard s;
  EXPECT_FALSE(parse_shard("2/2", s).ok());
  EXPECT_FALSE(parse_shard("1", s).ok());
  EXPECT_FALSE(parse_shard("-1/2", s).ok());
  EXPECT_FALSE(parse_shard(" 1/2", s).ok());
  EXPECT_FALSE(parse_shard("0/18446744073709551616", s).ok());  // strtoull saturated it to 2^64 - 1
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
  const auto m = nlohmann::json::parse(campaign_summary_json(p, t.state(), rule, run), nullptr, false);
  ASSERT_TRUE(m.is_object());
  for (const char* k : {"estimate", "clopper_pearson", "wilson", "trials", "failures", "errors", "rule",
                        "decision", "trials_per_s"}) {
    EXPECT_TRUE(m.contains(k)) << k;
  }
  EXPECT_DOUBLE_EQ(m.at("estimate").get<double>(), 0.25);
  EXPECT_EQ(m.at("decision"), "fixed count reached");
  EXPECT_EQ(m.at("decided"), true);
  ASSERT_EQ(m.at("clopper_pearson").size(), 2u);
  EXPECT_LT(m.at("clopper_pearson")[0].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(m.at("trials_per_s").get<double>(), 2.5);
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
