// End-to-end tests of `flotilla verify` and `flotilla merge` on a tiny scenario whose outcome the inputs
// decide (tiny-guard.conf): resume after a kill, independence of the job count and of sharding; and trials
// of a real Paparazzi scenario that repeat bit for bit whatever the job count and the machine's load.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/support/test_files.h"
#include "verify/campaign/directory_lock.h"
#include "verify/campaign/trial_record.h"

namespace flotilla::verify {
namespace {

namespace fs = std::filesystem;

const std::string kFlotilla = FLOTILLA_PATH;
const std::string kScenario = std::string(FLOTILLA_SOURCE_DIR) + "/tests/verify_campaign/tiny-guard.conf";

std::string temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("flotilla-e2e-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p.string();
}

// Runs flotilla with `args`; returns the exit code, output in `log`.
int run(const std::vector<std::string>& args, std::string* log = nullptr) {
  std::string cmd = kFlotilla;
  for (const auto& a : args) cmd += " '" + a + "'";
  int code = -1;
  const std::string out = flotilla::testing::run_shell(cmd, &code);
  if (log != nullptr) *log = out;
  return code;
}

// The JSON file at `path` (a summary.json); null when it is missing or not JSON.
nlohmann::json read_json(const std::string& path) {
  std::ifstream f(path);
  auto j = nlohmann::json::parse(f, nullptr, /*allow_exceptions=*/false);
  EXPECT_FALSE(j.is_discarded()) << path;
  return j.is_discarded() ? nlohmann::json() : j;
}

// trial -> its whole trials.csv row but wall_s: what must agree between runs (trials are deterministic:
// outcome, figures and digest alike).
std::map<uint64_t, std::string> results(const std::string& dir) {
  TrialTable t;
  EXPECT_TRUE(read_trials_csv(dir + "/trials.csv", t).ok());
  std::map<uint64_t, std::string> m;
  for (TrialRecord r : t.rows) {
    EXPECT_EQ(r.digest.size(), 32u) << "trial " << r.trial << " in " << dir;
    r.wall_s = 0;
    EXPECT_TRUE(m.emplace(r.trial, format_trial_row(r)).second) << "trial " << r.trial << " twice in " << dir;
  }
  return m;
}

std::vector<std::string> verify_args(const std::string& out, const std::string& trials,
                                     const std::string& jobs) {
  return {"verify", kScenario, "--out", out, "--trials", trials, "--jobs", jobs, "--seed", "5"};
}

// Tests that a folder another campaign holds is refused with one error naming it and the holder, its rows
// untouched (two campaigns on one folder used to interleave rows and break each other's trials); once the
// holder is gone the campaign runs there again.
TEST(CampaignE2e, ASecondCampaignOnTheSameFolderIsRefused) {
  const std::string dir = temp_dir("locked");
  std::string log;
  ASSERT_EQ(run(verify_args(dir, "4", "1"), &log), 0) << log;
  const auto before = results(dir);
  ASSERT_EQ(before.size(), 4u);
  {
    DirectoryLock holder;  // stands for a campaign running there
    ASSERT_TRUE(DirectoryLock::acquire(dir, holder).ok());
    EXPECT_EQ(run(verify_args(dir, "4", "1"), &log), 2) << log;
    EXPECT_NE(log.find(dir + " is in use by another campaign (pid " + std::to_string(::getpid()) + ")"),
              std::string::npos)
        << log;
    EXPECT_EQ(results(dir), before);
  }
  ASSERT_EQ(run(verify_args(dir, "4", "1"), &log), 0) << log;  // resumed: nothing left to run
  EXPECT_EQ(results(dir), before);
}

// Tests that the result does not depend on --jobs, and that 2 shards merged equal the unsharded campaign.
TEST(CampaignE2e, JobsAndShardsDoNotChangeResults) {
  const std::string one = temp_dir("jobs1"), two = temp_dir("jobs2"), s0 = temp_dir("s0"),
                    s1 = temp_dir("s1"), merged = temp_dir("merged");
  std::string log;
  ASSERT_EQ(run(verify_args(one, "6", "1"), &log), 0) << log;
  EXPECT_NE(log.find("trials_per_s="), std::string::npos) << log;
  ASSERT_EQ(run(verify_args(two, "6", "2"), &log), 0) << log;
  const auto r1 = results(one);
  ASSERT_EQ(r1.size(), 6u);
  EXPECT_EQ(results(two), r1);
  auto shard = [&](const std::string& dir, const char* which) {
    auto a = verify_args(dir, "6", "1");
    a.insert(a.end(), {"--shard", which});
    return a;
  };
  ASSERT_EQ(run(shard(s0, "0/2"), &log), 0) << log;
  ASSERT_EQ(run(shard(s1, "1/2"), &log), 0) << log;
  EXPECT_EQ(results(s0).size(), 3u);
  ASSERT_EQ(run({"merge", merged, s0, s1}, &log), 0) << log;
  EXPECT_EQ(results(merged), r1);
  const nlohmann::json a = read_json(one + "/summary.json"), b = read_json(merged + "/summary.json");
  for (const char* k : {"estimate", "clopper_pearson", "wilson", "trials", "failures", "decision"})
    EXPECT_EQ(a.at(k), b.at(k)) << k;
  // Merging into a folder that holds trials keeps them: one shard at a time, or a shard into the other
  // (which used to replace its rows with the other's).
  const std::string stepwise = temp_dir("stepwise");
  EXPECT_EQ(run({"merge", stepwise, s0}, &log), 3) << "gaps: " << log;
  ASSERT_EQ(run({"merge", stepwise, s1}, &log), 0) << log;
  EXPECT_NE(log.find("already holds trials: they are merged too"), std::string::npos) << log;
  EXPECT_EQ(results(stepwise), r1);
  ASSERT_EQ(run({"merge", s0, s1}, &log), 0) << log;
  EXPECT_EQ(results(s0), r1);
  EXPECT_EQ(run({"merge", s1, one, "--out", merged}, &log), 2);
  EXPECT_NE(log.find("unknown option --out"), std::string::npos) << log;
}

// Tests that a row torn in the middle (as a kill during the write leaves it) is dropped and re-run, so every
// index ends up exactly once; and that other parameters are refused.
TEST(CampaignE2e, ResumesAfterATornWrite) {
  const std::string dir = temp_dir("torn");
  std::string log;
  ASSERT_EQ(run(verify_args(dir, "3", "2"), &log), 0) << log;
  const auto before = results(dir);
  ASSERT_EQ(before.size(), 3u);
  const auto size = fs::file_size(dir + "/trials.csv");
  fs::resize_file(dir + "/trials.csv", size - 20);  // the last row loses its tail and its newline
  TrialTable torn;
  ASSERT_TRUE(read_trials_csv(dir + "/trials.csv", torn).ok());
  ASSERT_EQ(torn.rows.size(), 2u);
  ASSERT_EQ(run(verify_args(dir, "5", "2"), &log), 2) << "a different --trials is another campaign: " << log;
  EXPECT_NE(log.find("rule was"), std::string::npos) << log;
  ASSERT_EQ(run(verify_args(dir, "3", "2"), &log), 0) << log;
  EXPECT_EQ(results(dir), before);  // the re-run trial gives the row it gave before, digest included
}

// Tests that SIGKILL in the middle of a campaign loses nothing that was written and duplicates nothing.
TEST(CampaignE2e, ResumesAfterSigkill) {
  const std::string dir = temp_dir("kill");
  const auto args = verify_args(dir, "8", "2");
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(kFlotilla.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  // Kill once at least two rows exist (trials take about half a second each; no time is asserted).
  for (int i = 0; i < 600; ++i) {
    TrialTable t;
    if (read_trials_csv(dir + "/trials.csv", t).ok() && t.rows.size() >= 2) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const auto partial = results(dir);
  ASSERT_GE(partial.size(), 2u);
  std::string log;
  ASSERT_EQ(run(args, &log), 0) << log;
  const auto all = results(dir);
  ASSERT_EQ(all.size(), 8u);
  for (const auto& [trial, key] : partial) EXPECT_EQ(all.at(trial), key) << trial;
  // Row by row, the killed and resumed campaign equals one that ran without interruption.
  const std::string whole = temp_dir("whole");
  ASSERT_EQ(run(verify_args(whole, "8", "2"), &log), 0) << log;
  EXPECT_EQ(results(whole), all);
}

using flotilla::testing::file_text;

std::string first_line(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  return line;
}

// Expects the report's figure BASE (relative to DIR) as BASE.svg (XML) and BASE.png, both drawn, and linked
// from the report `md` by relative paths.
void expect_figure(const std::string& dir, const std::string& base, const std::string& md) {
  const std::string svg = file_text(dir + "/" + base + ".svg"), png = file_text(dir + "/" + base + ".png");
  EXPECT_TRUE(svg.starts_with("<?xml") || svg.starts_with("<svg")) << base << ".svg: " << svg.substr(0, 80);
  EXPECT_NE(svg.find("</svg>"), std::string::npos) << base << ".svg";
  EXPECT_GT(png.size(), 5000u) << base << ".png";
  EXPECT_EQ(png.substr(0, 4), "\x89PNG") << base << ".png";
  EXPECT_NE(md.find("](" + base + ".png)"), std::string::npos) << md;
  EXPECT_NE(md.find("[SVG](" + base + ".svg)"), std::string::npos) << md;
}

// Tests that `flotilla report` re-runs the first failing trial, states the re-run's outcome and digest and
// that they equal the trials.csv row; and that it says so loudly when a row's digest does not repeat.
TEST(CampaignE2e, ReportComparesTheReRunWithTheTrialsRow) {
  const std::string dir = temp_dir("report");
  std::string log;
  ASSERT_EQ(run(verify_args(dir, "6", "2"), &log), 0) << log;
  TrialTable t;
  ASSERT_TRUE(read_trials_csv(dir + "/trials.csv", t).ok());
  const auto first = std::find_if(t.rows.begin(), t.rows.end(),
                                  [](const TrialRecord& r) { return r.outcome == TrialOutcome::kFailure; });
  ASSERT_NE(first, t.rows.end()) << "seed 5 draws a failing trial among the first 6";
  ASSERT_EQ(run({"report", dir, "--out", dir + "/report.md"}, &log), 0) << log;
  std::string md = file_text(dir + "/report.md");
  EXPECT_NE(
      md.find("re-run for this figure: failure, digest `" + first->digest + "`, the same as in trials.csv"),
      std::string::npos)
      << md;
  EXPECT_EQ(md.find(FLOTILLA_SOURCE_DIR), std::string::npos) << "no absolute paths in the report:\n" << md;
  EXPECT_EQ(md.find(dir), std::string::npos) << "no absolute paths in the report:\n" << md;
  // The trial's figure, and its data: the re-run's recording with the outcome it marks.
  const std::string name = fs::path(dir).filename().string();
  const std::string trial = "figures/" + name + "-trial-" + std::to_string(first->trial);
  expect_figure(dir, trial, md);
  EXPECT_TRUE(first_line(dir + "/" + trial + "/poses.csv").starts_with("t_s,agent,role,true_x_m,true_y_m,"));
  EXPECT_TRUE(
      first_line(dir + "/" + trial + "/outcome.csv").starts_with("outcome,failure_kind,first_failure_s,"));
  EXPECT_NE(file_text(dir + "/" + trial + ".svg").find("picture at "), std::string::npos);
  expect_figure(dir, "figures/" + name + "-estimate", md);
  // A row whose digest the re-run does not give (as a non-deterministic build would leave it).
  std::string csv = file_text(dir + "/trials.csv");
  csv.replace(csv.find(first->digest), first->digest.size(), std::string(32, '0'));
  std::ofstream(dir + "/trials.csv") << csv;
  ASSERT_EQ(run({"report", dir, "--out", dir + "/report.md"}, &log), 0) << log;
  md = file_text(dir + "/report.md");
  EXPECT_NE(md.find("**The re-run differs from trials.csv**"), std::string::npos) << md;
  EXPECT_NE(log.find("did not repeat on re-run"), std::string::npos) << log;
}

// Tests that the report puts the paper's figures beside ours (paper.*), attributes on attribute.inputs only,
// and that `flotilla attribute` takes the scenario's attribute.inputs unless --inputs is given.
TEST(CampaignE2e, ReportShowsThePapersFiguresAndTheChosenInputs) {
  const std::string dir = temp_dir("paper");
  std::string log;
  auto args = verify_args(dir, "12", "2");
  args.insert(args.end(), {"--set", "paper.failure_rate=0.0011", "--set", "paper.cv_auc=0.87", "--set",
                           "paper.reference=Table I, test", "--set", "attribute.inputs=distance"});
  ASSERT_EQ(run(args, &log), 0) << log;
  ASSERT_EQ(run({"report", dir, "--out", dir + "/report.md", "--no-trajectory"}, &log), 0) << log;
  const std::string md = file_text(dir + "/report.md");
  EXPECT_NE(md.find("| 0.0011 (Table I, test) |"), std::string::npos) << md;
  // The estimate and ROC figures with the data they are drawn from.
  const std::string figures = dir + "/figures/" + fs::path(dir).filename().string();
  expect_figure(dir, "figures/" + fs::path(dir).filename().string() + "-estimate", md);
  expect_figure(dir, "figures/" + fs::path(dir).filename().string() + "-roc", md);
  EXPECT_EQ(first_line(figures + "-estimate.csv"), "trials,estimate,ci_lower,ci_upper");
  EXPECT_EQ(first_line(figures + "-roc.csv"), "false_positive_rate,true_positive_rate");
  EXPECT_NE(file_text(figures + "-roc.svg").find("AUC"), std::string::npos) << "no AUC in the ROC's legend";
  EXPECT_NE(file_text(figures + "-estimate.svg").find("Clopper-Pearson"), std::string::npos);
  EXPECT_NE(md.find("(the paper: 0.8700)"), std::string::npos) << md;
  EXPECT_NE(md.find("Inputs (attribute.inputs): distance."), std::string::npos) << md;
  EXPECT_EQ(md.find("| guard_x"), std::string::npos) << md;  // not an attribution input
  ASSERT_EQ(run({"attribute", dir, "--full"}, &log), 0) << log;
  EXPECT_EQ(log.find("guard_x"), std::string::npos) << log;
  EXPECT_NE(log.find("distance"), std::string::npos) << log;
  // --inputs wins over the scenario's list, and a column the trials lack is named.
  EXPECT_EQ(run({"attribute", dir, "--inputs", "theta0"}, &log), 2) << log;  // a usage error
  EXPECT_NE(log.find("no input column \"theta0\""), std::string::npos) << log;
}

// Tests that a lockstep campaign runs unpaced by default (the daemons get the largest time scale), that
// --paced keeps the scenario's, and that the pace changes nothing in the rows.
TEST(CampaignE2e, UnpacedByDefaultAndThePaceChangesNothing) {
  const std::string fast = temp_dir("unpaced"), slow = temp_dir("paced");
  std::string log;
  auto args = verify_args(fast, "4", "2");
  args.push_back("--keep-trials");
  ASSERT_EQ(run(args, &log), 0) << log;
  args = verify_args(slow, "4", "2");
  args.insert(args.end(), {"--keep-trials", "--paced"});
  ASSERT_EQ(run(args, &log), 0) << log;
  EXPECT_NE(file_text(fast + "/trials/0/vip/flotillad.conf").find("sim.time_scale = 1000"),
            std::string::npos);
  EXPECT_NE(file_text(slow + "/trials/0/vip/flotillad.conf").find("sim.time_scale = 50"), std::string::npos);
  EXPECT_EQ(results(fast), results(slow));
}

// Two processes that keep both cores busy while they live (killed on destruction).
class CpuHog {
 public:
  CpuHog() {
    for (pid_t& p : pids_) {
      p = ::fork();
      if (p == 0) {
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive a crashed test
        volatile uint64_t spins = 0;
        for (;;) spins = spins + 1;
      }
    }
  }
  ~CpuHog() {
    for (pid_t p : pids_) {
      if (p > 0) ::kill(p, SIGKILL);
    }
    for (pid_t p : pids_) {
      if (p > 0) ::waitpid(p, nullptr, 0);
    }
  }

 private:
  pid_t pids_[2] = {-1, -1};
};

// Tests the determinism guarantee on a real Paparazzi scenario (tight-short of Table I, 100 simulated s): 20
// trials at --jobs 1 on a quiet machine and at --jobs 2 beside two processes spinning on both cores give
// identical rows: outcome, first_failure_s, every figure and the digest of every truth sample.
TEST(CampaignE2e, TrialsRepeatBitForBitAcrossJobsAndLoad) {
  const std::string scenario = std::string(FLOTILLA_SOURCE_DIR) + "/scenarios/boats/tight-short.conf";
  auto args = [&](const std::string& out, const char* jobs) {
    return std::vector<std::string>{"verify", scenario, "--out",  out,  "--trials", "20",
                                    "--jobs", jobs,     "--seed", "13", "--set",    "mission.duration_s=100"};
  };
  const std::string quiet = temp_dir("quiet"), loaded = temp_dir("loaded");
  std::string log;
  ASSERT_EQ(run(args(quiet, "1"), &log), 0) << log;
  {
    CpuHog hog;
    ASSERT_EQ(run(args(loaded, "2"), &log), 0) << log;
  }
  const auto a = results(quiet), b = results(loaded);
  ASSERT_EQ(a.size(), 20u);
  size_t failures = 0;
  for (const auto& [trial, row] : a) {
    EXPECT_EQ(b.at(trial), row) << "trial " << trial;
    const bool failed = row.find(",failure,") != std::string::npos;
    failures += failed ? 1 : 0;
    // A failing row says what failed (the failure column): a picture or a collision.
    if (failed) {
      EXPECT_TRUE(row.find(",picture,") != std::string::npos ||
                  row.find(",collision,") != std::string::npos ||
                  row.find(",picture+collision,") != std::string::npos)
          << row;
    }
  }
  EXPECT_GT(failures, 0u) << "the comparison should cover failing trials too";
}

// Expects `flotilla sil SCENARIO --trial K --seed S --proposal FILE` to re-run `row` of an
// importance-sampling campaign: the same weight (all 17 digits) and the same digest.
void expect_sil_reruns_row(const std::string& scenario, int seed, const std::string& proposal,
                           const TrialRecord& row) {
  std::string log;
  ASSERT_EQ(run({"sil", scenario, "--trial", std::to_string(row.trial), "--seed", std::to_string(seed),
                 "--proposal", proposal, "--out", temp_dir("is-sil")},
                &log),
            0)
      << log;
  char weight[64];
  std::snprintf(weight, sizeof weight, "weight=%.17g\n", row.weight);
  EXPECT_NE(log.find(weight), std::string::npos) << log;
  EXPECT_NE(log.find("digest=" + row.digest), std::string::npos) << log;
}

// Tests --method importance end to end on the rare-event benchmark (scenarios/rare/guard-offset.conf, a
// failure rate near 3 %): the cross-entropy stage writes its iterations and a proposal; the estimate is the
// mean of weight x failed over trials.csv; the proposal draws failures far more often than the scenario
// does; a campaign given that proposal file repeats the rows; `flotilla sil --proposal` prints the row's
// weight and digest; and SPRT, which counts unweighted failures, is refused.
TEST(CampaignE2e, ImportanceSamplingWeighsTrialsDrawnFromAFittedProposal) {
  const std::string scenario = std::string(FLOTILLA_SOURCE_DIR) + "/scenarios/rare/guard-offset.conf";
  const std::string fitted = temp_dir("is-fitted"), given = temp_dir("is-given");
  std::string log;
  ASSERT_EQ(run({"verify", scenario, "--out", fitted, "--method", "importance", "--ce-samples", "100",
                 "--ce-iterations", "3", "--trials", "200", "--jobs", "2", "--seed", "3"},
                &log),
            0)
      << log;
  EXPECT_NE(log.find("method=importance"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(fitted + "/ce/iteration-0.csv"));
  const std::string proposal = fitted + "/proposal.txt";
  ASSERT_TRUE(fs::exists(proposal));

  TrialTable t;
  ASSERT_TRUE(read_trials_csv(fitted + "/trials.csv", t).ok());
  ASSERT_EQ(t.rows.size(), 200u);
  double weighted = 0;
  size_t failures = 0, weights_not_one = 0;
  for (const TrialRecord& r : t.rows) {
    ASSERT_NE(r.outcome, TrialOutcome::kError) << "trial " << r.trial;
    const bool failed = r.outcome == TrialOutcome::kFailure;
    weighted += failed ? r.weight : 0.0;
    failures += failed ? 1 : 0;
    weights_not_one += r.weight != 1.0 ? 1 : 0;
  }
  EXPECT_EQ(weights_not_one, t.rows.size()) << "every input is drawn from the proposal";
  EXPECT_GT(failures, 20u) << "the proposal should draw failures far more often than the scenario's ~3 %";
  const nlohmann::json summary = read_json(fitted + "/summary.json");
  EXPECT_EQ(summary.at("method"), "importance");
  const double estimate = summary.at("estimate").get<double>();
  EXPECT_NEAR(estimate, weighted / 200.0, 1e-12);
  EXPECT_GT(estimate, 0.01);  // about 0.028 by the geometry (see the scenario's comment)
  EXPECT_LT(estimate, 0.07);
  EXPECT_GT(summary.at("effective_sample_size").get<double>(), 10.0);
  EXPECT_EQ(summary.count("clopper_pearson"), 0u) << "an unweighted interval says nothing here";

  ASSERT_EQ(run({"verify", scenario, "--out", given, "--method", "importance", "--proposal", proposal,
                 "--trials", "200", "--jobs", "1", "--seed", "3"},
                &log),
            0)
      << log;
  EXPECT_FALSE(fs::exists(given + "/ce"));
  EXPECT_EQ(results(given), results(fitted));

  expect_sil_reruns_row(scenario, 3, proposal, t.rows.front());

  EXPECT_EQ(
      run({"verify", scenario, "--out", temp_dir("is-sprt"), "--method", "importance", "--sprt", "0.01"},
          &log),
      2);
  EXPECT_NE(log.find("--sprt"), std::string::npos) << log;
}

// Tests --ce-mixture: the cross-entropy stage draws the scenario's two normal inputs jointly from a
// Gaussian mixture, writes it as a joint block, and `flotilla sil --proposal` re-runs a row with its weight
// and digest; the flag is refused where it means nothing.
TEST(CampaignE2e, ImportanceSamplingWithAJointMixtureOverTheNormalInputs) {
  const std::string scenario = std::string(FLOTILLA_SOURCE_DIR) + "/scenarios/rare/guard-offset.conf";
  const std::string dir = temp_dir("is-mixture");
  std::string log;
  ASSERT_EQ(
      run({"verify", scenario, "--out", dir, "--method", "importance", "--ce-mixture", "2", "--ce-samples",
           "60", "--ce-iterations", "3", "--trials", "60", "--jobs", "2", "--seed", "4"},
          &log),
      0)
      << log;
  std::ifstream f(dir + "/proposal.txt");
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("joint.inputs = guard_y, photo_y\n"), std::string::npos) << text;
  EXPECT_NE(text.find("joint.1.covariance = "), std::string::npos) << text;
  EXPECT_EQ(text.find("input.guard_y"), std::string::npos) << text;
  TrialTable t;
  ASSERT_TRUE(read_trials_csv(dir + "/trials.csv", t).ok());
  ASSERT_EQ(t.rows.size(), 60u);
  expect_sil_reruns_row(scenario, 4, dir + "/proposal.txt", t.rows.back());

  EXPECT_EQ(run({"verify", scenario, "--out", temp_dir("is-mixture-bad"), "--ce-mixture", "2"}, &log), 2);
  EXPECT_NE(log.find("--ce-mixture need --method importance"), std::string::npos) << log;
  EXPECT_EQ(run({"verify", scenario, "--out", temp_dir("is-mixture-bad"), "--method", "importance",
                 "--ce-mixture", "2", "--proposal", dir + "/proposal.txt"},
                &log),
            2);
  EXPECT_NE(log.find("--ce-mixture shapes"), std::string::npos) << log;
  EXPECT_EQ(run({"verify", scenario, "--out", temp_dir("is-mixture-bad"), "--method", "importance",
                 "--ce-mixture", "0"},
                &log),
            2);
  EXPECT_NE(log.find("--ce-mixture: 0 must be between 1 and 8"), std::string::npos) << log;
  EXPECT_EQ(run({"verify", kScenario, "--out", temp_dir("is-mixture-bad"), "--method", "importance",
                 "--ce-mixture", "2"},
                &log),
            2);
  EXPECT_NE(log.find("no normal(mu, sigma) input"), std::string::npos) << log;
}

// Tests that the cross-entropy stage's iteration files name every column of their rows, the derived inputs
// of mission.derived_inputs included (they were missing from the header, so the rows had more cells).
TEST(CampaignE2e, CrossEntropyIterationFilesNameTheDerivedInputs) {
  const std::string scenario = std::string(FLOTILLA_SOURCE_DIR) + "/scenarios/paper/table1-tight-short.conf";
  const std::string dir = temp_dir("is-derived");
  std::string log;
  ASSERT_EQ(run({"verify", scenario, "--set", "mission.duration_s=8", "--out", dir, "--method", "importance",
                 "--ce-samples", "6", "--ce-iterations", "1", "--trials", "2", "--jobs", "2"},
                &log),
            0)
      << log;
  TrialTable ce;
  ASSERT_TRUE(read_trials_csv(dir + "/ce/iteration-0.csv", ce).ok());
  ASSERT_EQ(ce.rows.size(), 6u);
  EXPECT_NE(std::find(ce.input_names.begin(), ce.input_names.end(), "theta0"), ce.input_names.end());
  EXPECT_EQ(ce.rows[0].inputs.size(), ce.input_names.size());
}

// Tests that usage errors exit 2 with a message naming the flag.
TEST(CampaignE2e, BadFlagsNameTheFlag) {
  std::string log;
  EXPECT_EQ(run({"verify", kScenario, "--out", temp_dir("bad"), "--jobs", "0"}, &log), 2);
  EXPECT_NE(log.find("--jobs"), std::string::npos) << log;
  EXPECT_EQ(run({"verify", kScenario, "--out", temp_dir("bad"), "--confidence", "1.5"}, &log), 2);
  EXPECT_NE(log.find("--confidence"), std::string::npos) << log;
  for (const char* seed : {"-1", "18446744073709551616"}) {  // strtoull took both (as 2^64 - 1)
    EXPECT_EQ(run({"verify", kScenario, "--out", temp_dir("bad"), "--seed", seed}, &log), 2) << seed;
    EXPECT_NE(log.find("--seed: \"" + std::string(seed) + "\" is not a whole number"), std::string::npos)
        << log;
    EXPECT_EQ(run({"sil", kScenario, "--trial", seed}, &log), 2) << seed;
    EXPECT_NE(log.find("--trial: \"" + std::string(seed) + "\" is not a whole number"), std::string::npos)
        << log;
  }
  EXPECT_EQ(run({"merge", temp_dir("m"), temp_dir("nothing")}, &log), 1);
  EXPECT_NE(log.find("no campaign.json"), std::string::npos) << log;
}

// Tests the command-line conventions: --opt=value as well as --opt value, a mistyped flag named as unknown
// (not as an option that "needs a value"), and --version.
TEST(CampaignE2e, LongOptionsTakeEitherSpelling) {
  const std::string dir = temp_dir("equals");
  std::string log;
  ASSERT_EQ(run({"verify", kScenario, "--out=" + dir, "--trials=2", "--jobs=2", "--seed=3"}, &log), 0) << log;
  EXPECT_EQ(results(dir).size(), 2u);
  EXPECT_EQ(run({"verify", kScenario, "--out", temp_dir("typo"), "--keep-trial"}, &log), 2);
  EXPECT_NE(log.find("unknown option '--keep-trial'"), std::string::npos) << log;
  EXPECT_EQ(log.find("needs a value"), std::string::npos) << log;
  EXPECT_EQ(run({"--version"}, &log), 0);
  EXPECT_EQ(log.rfind("flotilla ", 0), 0u) << log;
}

}  // namespace
}  // namespace flotilla::verify
