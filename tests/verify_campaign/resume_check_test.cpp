// Tests that resuming a campaign refuses a trials.csv whose rows were not produced by this campaign: a trial
// index twice, or inputs that (seed, index) does not draw (issue 15, defect 20).
#include "verify/campaign/resume_check.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/scoped_temp_dir.h"
#include "verify/campaign/campaign_runner.h"
#include "verify/sil/trial_setup.h"

namespace flotilla::verify {
namespace {

namespace fs = std::filesystem;

constexpr uint64_t kSeed = 7;

class ResumeCheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::vector<std::string> errors;
    parse_scenario(
        "mission.duration_s = 10\ninput.speed = uniform(1, 2)\ninput.mode = choice(1, 2, 3)\n"
        "vehicle.a.role = vip\nvehicle.a.sim.boat.cruise_speed_mps = ${speed}\nvehicle.a.algorithm = hold\n",
        "t.conf", scenario_, errors);
    ASSERT_TRUE(errors.empty()) << errors.front();
  }

  // The row run_trial() would write for `trial` (outcome aside).
  TrialRecord row(uint64_t trial) {
    TrialInputs in;
    EXPECT_TRUE(draw_trial_inputs(scenario_, kSeed, trial, in).ok());
    TrialRecord r;
    r.trial = trial;
    r.seed = kSeed;
    for (const auto& [name, v] : in.values) r.inputs.emplace_back(name, v.text());
    r.outcome = TrialOutcome::kSuccess;
    return r;
  }
  // Writes `rows` as trials.csv and returns what check_resumed_rows() says of it.
  Status check(const std::vector<TrialRecord>& rows) {
    EXPECT_TRUE(write_trials_csv(csv_, {"speed", "mode"}, rows).ok());
    TrialTable table;
    EXPECT_TRUE(read_trials_csv(csv_, table).ok());
    return check_resumed_rows(csv_, table, scenario_, kSeed, nullptr);
  }

  Scenario scenario_;
  flotilla::testing::ScopedTempDir tmp_{"resume"};
  std::string dir_ = tmp_.path();
  std::string csv_ = dir_ + "/trials.csv";
};

// Tests that the rows a campaign writes pass.
TEST_F(ResumeCheckTest, AcceptsTheRowsTheCampaignDraws) {
  const Status s = check({row(0), row(1), row(5)});
  EXPECT_TRUE(s.ok()) << s.message();
}

// Tests that a trial index on two rows is refused, naming both lines.
TEST_F(ResumeCheckTest, RefusesADuplicateIndex) {
  const Status s = check({row(0), row(1), row(1)});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), csv_ + ":4: trial 1 is already on line 3: each trial index is one row");
}

// Tests that an input changed by hand is refused with FILE:LINE, the input, and both values.
TEST_F(ResumeCheckTest, RefusesInputsThatSeedAndIndexDoNotDraw) {
  TrialRecord forged = row(1);
  const std::string drawn = forged.inputs[0].second;
  forged.inputs[0].second = "1.99";
  const Status s = check({row(0), forged});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(),
            csv_ + ":3: trial 1: input speed is \"1.99\", but (seed 7, trial 1) draws \"" + drawn + "\"");
}

// Tests that a row of another seed is refused.
TEST_F(ResumeCheckTest, RefusesAnotherSeed) {
  TrialRecord other = row(0);
  other.seed = 8;
  const Status s = check({other});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), csv_ + ":2: trial 0: seed 8, the campaign's is 7");
}

// Tests that run_campaign (`flotilla verify` resuming DIR) refuses such a file before running any trial.
TEST_F(ResumeCheckTest, ResumeRefusesBeforeRunningAnything) {
  ASSERT_TRUE(write_trials_csv(csv_, {"speed", "mode"}, {row(0), row(0)}).ok());
  CampaignConfig c;
  c.scenario = scenario_;
  c.params.seed = kSeed;
  c.params.inputs = {"speed", "mode"};
  c.out_dir = dir_;
  c.env.flotillad = "/nonexistent/flotillad";
  CampaignResult out;
  const Status s = run_campaign(c, {}, out);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), csv_ + ":3: trial 0 is already on line 2: each trial index is one row");
  EXPECT_FALSE(fs::exists(dir_ + "/trials/0"));
}

}  // namespace
}  // namespace flotilla::verify
