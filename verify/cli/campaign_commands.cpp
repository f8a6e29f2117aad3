#include "verify/cli/campaign_commands.h"

#include <signal.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <sstream>

#include "hal/number_text.h"
#include "verify/campaign/atomic_write.h"
#include "verify/campaign/attribution.h"
#include "verify/campaign/campaign_report.h"
#include "verify/campaign/campaign_runner.h"
#include "verify/campaign/cross_entropy_stage.h"
#include "verify/campaign/directory_lock.h"
#include "verify/campaign/progress_line.h"
#include "verify/campaign/shard_merge.h"
#include "verify/cli/sil_command.h"
#include "verify/sil/derived_inputs.h"
#include "verify/sil/fleet_launcher.h"
#include "verify/sil/trial_setup.h"

namespace flotilla::verify {
namespace {

std::atomic<bool> g_interrupt{false};
void on_interrupt(int) {
  g_interrupt = true;
}

constexpr const char* kVerifyUsage =
    "usage: flotilla verify SCENARIO.conf --out DIR [--jobs N] [--seed S] [--set key=value]...\n"
    "         [--confidence 0.95] [--rel-error 0.05] [--min-failures 10] [--max-trials N]\n"
    "         [--trials N | --epsilon E --delta D | --sprt THETA [--alpha A] [--beta B] [--indifference I]]\n"
    "         [--errors-as-failures] [--shard I/N] [--keep-trials] [--paced] [--flotillad PATH]\n"
    "         [--method crude|importance [--proposal FILE | --ce-samples N --ce-rho R --ce-iterations K\n"
    "          --ce-mixture K] [--ce-only]]\n"
    "Runs trial 0, 1, 2, ... of the scenario (inputs drawn from --seed), N at a time, until the stopping "
    "rule\n"
    "decides over the contiguous completed prefix. DIR/trials.csv gets one row per finished trial at once;\n"
    "re-running the same command resumes. The default rule is --rel-error with --min-failures.\n"
    "Lockstep trials run as fast as the machine goes (their results do not depend on the pace); --paced\n"
    "keeps the scenario's mission.time_scale.\n"
    "--method importance estimates rare failures by importance sampling: a cross-entropy stage fits a\n"
    "proposal over the scenario's inputs (DIR/ce, DIR/proposal.txt; --proposal FILE skips it, --ce-only\n"
    "stops after it), then every trial is drawn from it and weighed by its likelihood ratio. --ce-mixture K\n"
    "draws the normal inputs jointly from K Gaussians (a coupled or two-sided failure region; give\n"
    "--ce-samples 1000 with it).\n"
    "Exit codes: 0 decided (or shard finished), 1 run-time failure, 2 usage or parameter error,\n"
    "3 interrupted, or --max-trials reached undecided.\n";

bool parse_u64(const std::string& flag, const std::string& v, uint64_t& out) {
  const std::optional<uint64_t> n = hal::parse_unsigned(v);
  if (!n) {
    std::fprintf(stderr, "flotilla: %s: \"%s\" is not a whole number from 0 to 2^64 - 1\n", flag.c_str(),
                 v.c_str());
    return false;
  }
  out = *n;
  return true;
}

bool parse_double(const std::string& flag, const std::string& v, double& out) {
  char* end = nullptr;
  out = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0') {
    std::fprintf(stderr, "flotilla: %s: \"%s\" is not a number\n", flag.c_str(), v.c_str());
    return false;
  }
  return true;
}

void install_interrupt_handler() {
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

void print_result_lines(const CampaignState& st, const CampaignRule& rule, const RunFigures& run) {
  const CampaignIntervals iv = campaign_intervals(st, rule.confidence);
  std::printf("decision=%s\n", st.decision().c_str());
  std::printf("trials=%llu failures=%llu errors=%llu estimate=%.6g\n",
              static_cast<unsigned long long>(st.counted), static_cast<unsigned long long>(st.failures),
              static_cast<unsigned long long>(st.errors), st.estimate());
  if (rule.importance) {
    std::printf(
        "method=importance interval=[%.6g,%.6g] confidence=%g relative_error=%.4f "
        "effective_sample_size=%.1f failure_effective_sample_size=%.1f\n",
        iv.importance.lower, iv.importance.upper, rule.confidence,
        st.weighted.relative_error(rule.confidence), st.weighted.effective_sample_size(),
        st.weighted.failure_effective_sample_size());
  } else {
    std::printf("clopper_pearson=[%.6f,%.6f] wilson=[%.6f,%.6f] confidence=%g\n", iv.clopper_pearson.lower,
                iv.clopper_pearson.upper, iv.wilson.lower, iv.wilson.upper, rule.confidence);
  }
  std::printf("trials_per_s=%.3f overrun_fraction=%.4f\n", run.trials_per_s, run.overrun_fraction);
}

// The lines of a proposal as campaign.json keeps them (format_proposal() without its trailing newline).
std::vector<std::string> proposal_lines(const std::vector<InputSpec>& specs, const Proposal& p) {
  std::vector<std::string> lines;
  std::istringstream in(format_proposal(specs, p));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string joined_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

// --method importance: the proposal of a campaign already started in DIR, else the one in --proposal FILE,
// else one fitted by the cross-entropy stage. Sets config.params.proposal. Returns -1 to go on with the
// campaign, or the exit code (--ce-only, or an error).
int choose_proposal(CampaignConfig& config, uint64_t seed, const std::string& out_dir,
                    const std::string& proposal_path, const CrossEntropyOptions& ce, bool ce_only,
                    const Shard& shard, const std::string& flotillad, unsigned jobs, Proposal& proposal) {
  std::vector<InputSpec> specs;
  if (Status s = scenario_input_specs(config.scenario, specs); !s.ok()) {
    std::fprintf(stderr, "flotilla verify: %s\n", s.message().c_str());
    return 2;
  }
  CampaignParams existing;
  bool found = false;
  (void)read_campaign_params(out_dir, existing, found);
  std::string text, where;
  if (found && !existing.proposal.empty() && proposal_path.empty()) {
    text = joined_lines(existing.proposal);  // resume: the proposal the campaign began with
    where = out_dir + "/campaign.json";
  } else if (!proposal_path.empty()) {
    std::ifstream f(proposal_path);
    if (!f) {
      std::fprintf(stderr, "flotilla verify: --proposal: cannot read %s\n", proposal_path.c_str());
      return 2;
    }
    std::stringstream ss;
    ss << f.rdbuf();
    text = ss.str();
    where = proposal_path;
  } else {
    if (shard.count > 1) {
      std::fputs(
          "flotilla verify: --method importance with --shard needs --proposal FILE (fit it once first: "
          "--ce-only --out DIR, then give DIR/proposal.txt to every shard)\n",
          stderr);
      return 2;
    }
    if (ce.mixture_components > 0 && with_joint_normals(specs, Proposal{}).joint.inputs.empty()) {
      std::fputs(
          "flotilla verify: --ce-mixture: the scenario has no normal(mu, sigma) input to draw jointly\n",
          stderr);
      return 2;
    }
    TrialEnvironment env;
    env.flotillad = flotillad;
    bool reached = false;
    auto report = [](const CrossEntropyIteration& it) {
      std::printf(
          "cross-entropy iteration %u: level %.4f (1 = failure), elite %zu, failures %llu, errors %llu\n",
          it.index, it.level, it.elite, static_cast<unsigned long long>(it.failures),
          static_cast<unsigned long long>(it.errors));
      std::fflush(stdout);
    };
    if (Status s = run_cross_entropy(config.scenario, seed, ce, out_dir, env, jobs, &g_interrupt, report,
                                     proposal, reached);
        !s.ok()) {
      std::fprintf(stderr, "flotilla verify: %s\n", s.message().c_str());
      return g_interrupt.load() ? 3 : 1;
    }
    if (!reached)
      std::printf(
          "cross-entropy: the iterations ran out below the failure level; the estimate stays unbiased "
          "but needs more trials\n");
    std::printf("proposal=%s/proposal.txt\n", out_dir.c_str());
    text = format_proposal(specs, proposal);
    where = out_dir + "/proposal.txt";
  }
  auto parsed = parse_proposal(specs, text, where);
  if (!parsed.ok()) {
    std::fprintf(stderr, "flotilla verify: %s\n", parsed.error().c_str());
    return 2;
  }
  proposal = parsed.value();
  config.params.proposal = proposal_lines(specs, proposal);
  return ce_only ? 0 : -1;
}

// The options of `flotilla verify` that take a value; anything else starting with '-' is unknown (so that a
// mistyped flag at the end is named as such, not as an option that "needs a value").
const std::set<std::string, std::less<>> kVerifyValued = {
    "--out",           "--set",        "--flotillad",  "--method",     "--proposal",    "--ce-samples",
    "--ce-iterations", "--ce-rho",     "--ce-mixture", "--shard",      "--jobs",        "--seed",
    "--min-failures",  "--max-trials", "--trials",     "--confidence", "--rel-error",   "--epsilon",
    "--delta",         "--sprt",       "--alpha",      "--beta",       "--indifference"};

}  // namespace

int run_verify_command(const std::vector<std::string>& args) {
  std::string scenario_path, out_dir, flotillad = executable_dir() + "/flotillad";
  std::vector<std::string> sets;
  RuleFlags flags;
  uint64_t seed = 1, jobs = 1;
  Shard shard;
  bool keep = false, paced = false, ce_only = false, ce_mixture_given = false;
  std::string method = "crude", proposal_path;
  CrossEntropyOptions ce;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string v;
    auto value = [&] {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "flotilla verify: %s needs a value\n", a.c_str());
        return false;
      }
      v = args[++i];
      return true;
    };
    uint64_t u = 0;
    double d = 0;
    if (a == "--help" || a == "-h") {
      std::fputs(kVerifyUsage, stdout);
      return 0;
    } else if (a == "--errors-as-failures") {
      flags.errors_as_failures = true;
    } else if (a == "--keep-trials") {
      keep = true;
    } else if (a == "--paced") {
      paced = true;
    } else if (a == "--ce-only") {
      ce_only = true;
    } else if (!a.starts_with("-")) {
      if (!scenario_path.empty()) {
        std::fprintf(stderr, "flotilla verify: unexpected argument '%s'\n%s", a.c_str(), kVerifyUsage);
        return 2;
      }
      scenario_path = a;
    } else if (!kVerifyValued.contains(a)) {
      std::fprintf(stderr, "flotilla verify: unknown option '%s'\n%s", a.c_str(), kVerifyUsage);
      return 2;
    } else if (!value()) {
      return 2;
    } else if (a == "--out") {
      out_dir = v;
    } else if (a == "--set") {
      sets.push_back(v);
    } else if (a == "--flotillad") {
      flotillad = v;
    } else if (a == "--method") {
      if (v != "crude" && v != "importance") {
        std::fprintf(stderr, "flotilla verify: --method: \"%s\" is not crude or importance\n", v.c_str());
        return 2;
      }
      method = v;
    } else if (a == "--proposal") {
      proposal_path = v;
    } else if (a == "--ce-samples" || a == "--ce-iterations") {
      if (!parse_u64(a, v, u)) return 2;
      if (u == 0 || u > 1000000) {
        std::fprintf(stderr, "flotilla verify: %s: %llu must be between 1 and 1000000\n", a.c_str(),
                     static_cast<unsigned long long>(u));
        return 2;
      }
      if (a == "--ce-samples") {
        ce.samples = u;
      } else {
        ce.max_iterations = static_cast<unsigned>(std::min<uint64_t>(u, 100));
      }
    } else if (a == "--ce-mixture") {
      if (!parse_u64(a, v, u)) return 2;
      if (u < 1 || u > 8) {
        std::fprintf(stderr, "flotilla verify: --ce-mixture: %llu must be between 1 and 8\n",
                     static_cast<unsigned long long>(u));
        return 2;
      }
      ce.mixture_components = u;
      ce_mixture_given = true;
    } else if (a == "--ce-rho") {
      if (!parse_double(a, v, d)) return 2;
      if (!(d > 0 && d < 1)) {
        std::fprintf(stderr, "flotilla verify: --ce-rho: %g not in (0, 1)\n", d);
        return 2;
      }
      ce.rho = d;
    } else if (a == "--shard") {
      if (Status s = parse_shard(v, shard); !s.ok()) {
        std::fprintf(stderr, "flotilla verify: %s\n", s.message().c_str());
        return 2;
      }
    } else if (a == "--jobs" || a == "--seed" || a == "--min-failures" || a == "--max-trials" ||
               a == "--trials") {
      if (!parse_u64(a, v, u)) return 2;
      if (a == "--jobs") jobs = u;
      if (a == "--seed") seed = u;
      if (a == "--min-failures") flags.min_failures = u;
      if (a == "--max-trials") flags.max_trials = u;
      if (a == "--trials") flags.trials = u;
    } else if (a == "--confidence" || a == "--rel-error" || a == "--epsilon" || a == "--delta" ||
               a == "--sprt" || a == "--alpha" || a == "--beta" || a == "--indifference") {
      if (!parse_double(a, v, d)) return 2;
      if (a == "--confidence") flags.confidence = d;
      if (a == "--rel-error") flags.rel_error = d;
      if (a == "--epsilon") flags.epsilon = d;
      if (a == "--delta") flags.delta = d;
      if (a == "--sprt") flags.sprt_theta = d;
      if (a == "--alpha") flags.alpha = d;
      if (a == "--beta") flags.beta = d;
      if (a == "--indifference") flags.indifference = d;
    } else {
      std::fprintf(stderr, "flotilla verify: unknown option '%s'\n%s", a.c_str(), kVerifyUsage);
      return 2;
    }
  }
  if (scenario_path.empty() || out_dir.empty()) {
    std::fputs(kVerifyUsage, stderr);
    return 2;
  }
  if (jobs == 0 || jobs > 256) {
    std::fprintf(stderr, "flotilla verify: --jobs: %llu must be between 1 and 256\n",
                 static_cast<unsigned long long>(jobs));
    return 2;
  }
  const bool importance = method == "importance";
  if (!importance && (ce_only || !proposal_path.empty() || ce_mixture_given)) {
    std::fputs("flotilla verify: --proposal, --ce-only and --ce-mixture need --method importance\n", stderr);
    return 2;
  }
  if (ce_mixture_given && !proposal_path.empty()) {
    std::fputs(
        "flotilla verify: --ce-mixture shapes the proposal the cross-entropy stage fits; --proposal "
        "FILE gives one already\n",
        stderr);
    return 2;
  }
  flags.importance = importance;
  auto rule = make_campaign_rule(flags);
  if (!rule.ok()) {
    std::fprintf(stderr, "flotilla verify: %s\n", rule.error().c_str());
    return 2;
  }
  if (shard.count > 1 && !rule.value().fixed() && !flags.max_trials) {
    std::fputs(
        "flotilla verify: --shard with a sequential rule needs --max-trials (each shard runs its share of "
        "0..max-1; merge decides)\n",
        stderr);
    return 2;
  }
  CampaignConfig config;
  std::vector<std::string> errors;
  load_scenario(scenario_path, sets, config.scenario, errors);
  if (!errors.empty()) {
    for (const std::string& e : errors) std::fprintf(stderr, "flotilla verify: %s\n", e.c_str());
    return 2;
  }
  if (Status s = describe_scenario(scenario_path, sets, config.params); !s.ok()) {
    std::fprintf(stderr, "flotilla verify: %s\n", s.message().c_str());
    return 2;
  }
  if (!paced) unpace(config.scenario);
  if (::access(flotillad.c_str(), X_OK) != 0) {
    std::fprintf(stderr, "flotilla verify: --flotillad: %s is not an executable\n", flotillad.c_str());
    return 2;
  }
  {
    // What only a daemon start would find (an unknown algorithm, impossible sim settings), on trial 0's
    // inputs, before any trial runs: otherwise every trial would be an error.
    TrialInputs inputs;
    std::vector<ResolvedVehicle> vehicles;
    Status s = draw_trial_inputs(config.scenario, seed, 0, inputs);
    if (s.ok()) s = resolve_vehicles(config.scenario, inputs, vehicles);
    if (s.ok() && config.scenario.derived_inputs) {
      std::vector<std::pair<std::string, std::string>> derived;
      s = compute_derived_inputs(vehicles, derived);
      if (!s.ok()) s = Status::error("mission.derived_inputs: " + s.message());
    }
    if (s.ok()) errors = check_fleet_config(config.scenario, vehicles);
    if (!s.ok()) errors.push_back(s.message());
    for (const std::string& e : errors) std::fprintf(stderr, "flotilla verify: %s\n", e.c_str());
    if (!errors.empty()) return 2;
  }
  config.params.seed = seed;
  config.params.rule = rule.value().describe();
  config.params.shard = shard.text();
  for (const auto& [name, spec] : config.scenario.inputs) config.params.inputs.push_back(name);
  if (config.scenario.derived_inputs) {
    for (const std::string& name : derived_input_names()) config.params.inputs.push_back(name);
  }
  // One campaign per folder (directory_lock.h), held until this command returns.
  std::error_code made;
  std::filesystem::create_directories(out_dir, made);
  if (made) {
    std::fprintf(stderr, "flotilla verify: %s: cannot create: %s\n", out_dir.c_str(), made.message().c_str());
    return 2;
  }
  DirectoryLock lock;
  if (Status s = DirectoryLock::acquire(out_dir, lock); !s.ok()) {
    std::fprintf(stderr, "flotilla verify: %s\n", s.message().c_str());
    return 2;
  }
  install_interrupt_handler();
  Proposal proposal;
  if (importance) {
    if (int rc = choose_proposal(config, seed, out_dir, proposal_path, ce, ce_only, shard, flotillad,
                                 static_cast<unsigned>(jobs), proposal);
        rc >= 0)
      return rc;
    config.env.proposal = &proposal;
  }
  config.rule = rule.value();
  config.shard = shard;
  config.jobs = static_cast<unsigned>(jobs);
  config.out_dir = out_dir;
  config.env.flotillad = flotillad;
  config.env.keep_dirs = keep;
  config.interrupt = &g_interrupt;

  const bool tty = ::isatty(STDOUT_FILENO) != 0;
  config.progress_period_s = tty ? 0.25 : 10.0;
  auto progress = [&](const CampaignProgress& p) {
    if (tty) {
      // One line redrawn in place, fitted to the terminal (a wider line would wrap and scroll): "\r", the
      // line, then erase to the end of the line (ECMA-48 EL).
      winsize ws{};
      const size_t columns = ::ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 1 ? ws.ws_col : 80;
      const std::string line = format_progress(p, config.rule, columns - 1);
      std::printf("\r%s\x1b[K%s", line.c_str(), p.final ? "\n" : "");
    } else {
      std::printf("%s\n", format_progress(p, config.rule).c_str());
    }
    std::fflush(stdout);
  };
  CampaignResult result;
  if (Status s = run_campaign(config, progress, result); !s.ok()) {
    std::fprintf(stderr, "flotilla verify: %s\n", s.message().c_str());
    return result.run.trials_run > 0 ? 1 : 2;  // nothing ran: a parameter or folder problem
  }
  if (shard.count > 1)
    std::printf("shard=%s rows=%llu\n", shard.text().c_str(),
                static_cast<unsigned long long>(result.run.rows));
  print_result_lines(result.state, config.rule, result.run);
  std::printf("summary=%s/summary.json\n", out_dir.c_str());
  if (result.interrupted) return 3;
  if (shard.count > 1) return 0;
  return result.state.check.stopped() ? 0 : 3;
}

int run_merge_command(const std::vector<std::string>& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    std::puts(
        "usage: flotilla merge OUT SHARD_DIR...\n"
        "Combines the shards' trials.csv into OUT (trials.csv sorted by index, campaign.json, summary.json)\n"
        "after checking they are one campaign with no trial index twice with different results; reports\n"
        "gaps and decides over the merged contiguous prefix. OUT can be resumed with flotilla verify;\n"
        "trials it already holds are merged too (merging again after more shards ran loses nothing).\n"
        "Exit codes: 0 decided, 1 overlap or unreadable shard, 2 usage, 3 undecided (gaps, too few).");
    return 0;
  }
  if (args.size() < 2) {
    std::fputs("usage: flotilla merge OUT SHARD_DIR...\n", stderr);
    return 2;
  }
  for (const std::string& a : args) {
    if (a.rfind("--", 0) == 0) {
      std::fprintf(stderr, "flotilla merge: unknown option %s (usage: flotilla merge OUT SHARD_DIR...)\n",
                   a.c_str());
      return 2;
    }
  }
  const std::string& out = args[0];
  std::vector<std::string> dirs(args.begin() + 1, args.end());
  // Trials OUT already holds are merged too, not replaced (it must then be the same campaign).
  std::error_code fs_error;  // a folder that does not exist is equivalent to none
  const bool out_is_a_shard = std::any_of(dirs.begin(), dirs.end(), [&](const std::string& d) {
    return std::filesystem::equivalent(d, out, fs_error);
  });
  if (!out_is_a_shard && std::filesystem::exists(out + "/trials.csv", fs_error)) {
    std::fprintf(stderr, "flotilla merge: %s already holds trials: they are merged too\n", out.c_str());
    dirs.push_back(out);
  }
  MergedTrials merged;
  CampaignRule rule;
  if (Status s = merge_shards(dirs, merged); !s.ok()) {
    std::fprintf(stderr, "flotilla merge: %s\n", s.message().c_str());
    return 1;
  }
  if (Status s = parse_rule_description(merged.params.rule, rule); !s.ok()) {
    std::fprintf(stderr, "flotilla merge: %s\n", s.message().c_str());
    return 1;
  }
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  const CampaignState st = decide(merged.rows, rule);
  RunFigures run;
  run.rows = merged.rows.size();
  run.gaps = merged.gaps.size();
  Status s = write_campaign_params(out, merged.params);
  if (s.ok()) s = write_trials_csv(out + "/trials.csv", merged.params.inputs, merged.rows);
  if (s.ok()) s = write_campaign_summary(out, campaign_summary_json(merged.params, st, rule, run));
  if (!s.ok()) {
    std::fprintf(stderr, "flotilla merge: %s\n", s.message().c_str());
    return 1;
  }
  std::printf("merged=%zu shards rows=%zu duplicates=%llu gaps=%zu\n", dirs.size(), merged.rows.size(),
              static_cast<unsigned long long>(merged.duplicates), merged.gaps.size());
  if (!merged.gaps.empty()) {
    std::string list;
    for (size_t i = 0; i < merged.gaps.size() && i < 10; ++i)
      list += (i ? "," : "") + std::to_string(merged.gaps[i]);
    std::fprintf(stderr,
                 "flotilla merge: %zu trial indices missing below the highest one (first: %s); the "
                 "decision uses trials before the first gap only\n",
                 merged.gaps.size(), list.c_str());
  }
  print_result_lines(st, rule, run);
  std::printf("summary=%s/summary.json\n", out.c_str());
  return st.check.stopped() ? 0 : 3;
}

namespace {

// The scenario's attribute.inputs for the campaign in `dir` (empty when it has none or cannot be read).
std::vector<std::string> scenario_attribute_inputs(const std::string& dir) {
  CampaignParams params;
  bool found = false;
  if (!read_campaign_params(dir, params, found).ok() || !found) return {};
  Scenario s;
  std::vector<std::string> errors;
  load_scenario(params.scenario_path, params.sets, s, errors);
  return errors.empty() ? s.attribute_inputs : std::vector<std::string>{};
}

}  // namespace

int run_attribute_command(const std::vector<std::string>& args) {
  constexpr const char* kUsage =
      "usage: flotilla attribute DIR [--full] [--main-effects] [--folds 5] [--seed S] [--threshold 0.05]\n"
      "                          [--inputs A,B,..]\n"
      "Logistic regression of failure on DIR/trials.csv's inputs (standardised, with squares and pairwise\n"
      "products unless --main-effects), backward elimination at --threshold unless --full, in-sample and\n"
      "stratified k-fold AUC, and a statsmodels-style summary (log-likelihood, LL-null, pseudo R^2, LLR\n"
      "p-value, 95 % intervals; `*` marks p < --threshold).\n"
      "--inputs: only these columns (default: the scenario's attribute.inputs, else every input column).\n"
      "Says when the fit is not to be trusted (separation, overfitting, too few events per term).\n"
      "Writes DIR/attribution.csv (term,beta,se,z,p,ci_low,ci_high) and DIR/attribution_scaling.csv\n"
      "(input,mean,sd). Exit codes: 0 fitted, 1 cannot fit, 2 usage.\n";
  std::string dir;
  AttributionOptions options;
  bool inputs_given = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    uint64_t u = 0;
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--full") {
      options.full = true;
    } else if (a == "--main-effects") {
      options.main_effects = true;
    } else if ((a == "--folds" || a == "--seed") && i + 1 < args.size()) {
      if (!parse_u64(a, args[++i], u)) return 2;
      (a == "--folds" ? options.folds : options.seed) = u;
    } else if (a == "--threshold" && i + 1 < args.size()) {
      if (!parse_double(a, args[++i], options.threshold)) return 2;
    } else if (a == "--inputs" && i + 1 < args.size()) {
      std::stringstream list(args[++i]);
      for (std::string name; std::getline(list, name, ',');) options.inputs.push_back(name);
      inputs_given = true;
    } else if (!a.starts_with("-") && dir.empty()) {
      dir = a;
    } else {
      std::fprintf(stderr, "flotilla attribute: unexpected argument '%s'\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (dir.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  TrialTable table;
  if (Status s = read_trials_csv(dir + "/trials.csv", table); !s.ok() || table.input_names.empty()) {
    std::fprintf(stderr, "flotilla attribute: %s\n",
                 s.ok() ? (dir + "/trials.csv: no trials or no inputs").c_str() : s.message().c_str());
    return s.ok() ? 1 : 2;
  }
  if (!inputs_given) options.inputs = scenario_attribute_inputs(dir);
  AttributionResult r;
  if (Status s = attribute_failures(table, options, r); !s.ok()) {
    std::fprintf(stderr, "flotilla attribute: %s\n", s.message().c_str());
    return s.message().starts_with("--") ? 2 : 1;
  }
  for (const auto& [name, text] : {std::pair{"/attribution.csv", attribution_csv(r)},
                                   std::pair{"/attribution_scaling.csv", attribution_scaling_csv(r)}}) {
    if (Status s = write_file_atomically(dir + name, text); !s.ok()) {
      std::fprintf(stderr, "flotilla attribute: %s\n", s.message().c_str());
      return 1;
    }
  }
  std::fputs(attribution_text(r).c_str(), stdout);
  std::printf("attribution=%s/attribution.csv\n", dir.c_str());
  return 0;
}

int run_report_command(const std::vector<std::string>& args) {
  constexpr const char* kUsage =
      "usage: flotilla report DIR... [--out report.md] [--no-trajectory] [--flotillad PATH]\n"
      "Writes a Markdown report: Table I (condition, failure rate, CI, trials) over the folders, Table II\n"
      "(attribution with AUC) per folder, the estimate and interval versus trial count, the ROC curve, and "
      "the\n"
      "trajectories of each folder's first failing trial (re-run with recording). Figures go next to the\n"
      "report. Exit codes: 0 written, 1 a folder could not be read, 2 usage.\n";
  ReportOptions options;
  options.flotillad = executable_dir() + "/flotillad";
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--out" && i + 1 < args.size()) {
      options.out_md = args[++i];
    } else if (a == "--flotillad" && i + 1 < args.size()) {
      options.flotillad = args[++i];
    } else if (a == "--no-trajectory") {
      options.trajectories = false;
    } else if (!a.starts_with("-")) {
      options.dirs.push_back(a);
    } else {
      std::fprintf(stderr, "flotilla report: unexpected argument '%s'\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (options.dirs.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  std::vector<std::string> notes;
  if (Status s = write_campaign_report(options, notes); !s.ok()) {
    std::fprintf(stderr, "flotilla report: %s\n", s.message().c_str());
    return 1;
  }
  for (const std::string& n : notes) std::fprintf(stderr, "flotilla report: %s\n", n.c_str());
  std::printf("report=%s\n", options.out_md.c_str());
  return 0;
}

}  // namespace flotilla::verify
