#include "verify/campaign/campaign_report.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "verify/campaign/attribution.h"
#include "verify/campaign/campaign_summary.h"
#include "verify/campaign/shard_merge.h"
#include "verify/sil/figure_script.h"
#include "verify/sil/fleet_launcher.h"
#include "verify/sil/outcome_file.h"
#include "verify/sil/recording.h"
#include "verify/sil/trajectory_plot.h"
#include "verify/sil/trial_setup.h"
#include "verify/stats/roc_auc.h"

namespace flotilla::verify {
namespace {

namespace fs = std::filesystem;

// A path as the report shows it: relative to the directory flotilla runs in (what one types there), so a
// report does not carry the machine's absolute paths; absolute only when it has no relative form.
std::string shown_path(const std::string& path) {
  std::error_code ec;
  const fs::path rel = fs::relative(path, fs::current_path(ec), ec);
  return ec || rel.empty() ? path : rel.string();
}

// A shell word for a --set override in a command line the reader may paste.
std::string shell_word(const std::string& text) {
  if (text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.,=+-/:") ==
      std::string::npos)
    return text;
  std::string out = "'";
  for (char ch : text) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

std::string f4(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4f", v);
  return buf;
}

// Round-trip precision for the figures' data files.
std::string g17(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

// "95 %" for 0.95.
std::string percent(double confidence) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g %%", confidence * 100);
  return buf;
}

// Four significant digits: rare failure rates (1.2e-04) keep their precision.
std::string g4(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

// The PNG shown inline, the SVG and the data beside it (paths relative to the report).
std::string figure_link(const std::string& alt, const std::string& base, const std::string& data) {
  return "![" + alt + "](" + base + ".png)\n\n([SVG](" + base + ".svg); data `" + data + "`)\n\n";
}

// One folder, read and decided.
struct Campaign {
  std::string dir, name;
  CampaignParams params;
  CampaignRule rule;
  TrialTable table;
  CampaignState state;
  CampaignIntervals intervals;
  Scenario scenario;  // as the campaign ran it (empty if it can no longer be read)
};

Status load(const std::string& dir, Campaign& c) {
  c.dir = dir;
  c.name = fs::path(dir).filename().string();
  if (c.name.empty() || c.name == ".") c.name = fs::path(dir).parent_path().filename().string();
  bool found = false;
  if (Status s = read_campaign_params(dir, c.params, found); !s.ok()) return s;
  if (!found) return Status::error(dir + ": no campaign.json (not a campaign folder)");
  if (Status s = parse_rule_description(c.params.rule, c.rule); !s.ok())
    return Status::error(dir + ": " + s.message());
  if (Status s = read_trials_csv(dir + "/trials.csv", c.table); !s.ok()) return s;
  std::sort(c.table.rows.begin(), c.table.rows.end(),
            [](const auto& a, const auto& b) { return a.trial < b.trial; });
  c.state = c.params.shard == "0/1" ? decide(c.table.rows, c.rule)
                                    : tally_rows(c.table.rows, c.rule.errors_as_failures, c.rule.importance);
  c.intervals = campaign_intervals(c.state, c.rule.confidence);
  // For attribute.inputs and the paper's figure; a scenario that cannot be read any more leaves them out.
  std::vector<std::string> errors;
  load_scenario(c.params.scenario_path, c.params.sets, c.scenario, errors);
  if (!errors.empty()) c.scenario = Scenario{};
  return Status();
}

// Estimate and interval after each counted trial in index order (at most ~300 points): `base`.csv
// (trials,estimate,ci_lower,ci_upper), drawn to `base`.svg and `base`.png.
Status draw_estimate(const Campaign& c, const std::string& base) {
  CampaignTracker t(c.rule);
  const std::string csv = base + ".csv";
  std::ofstream f(csv);
  f << "trials,estimate,ci_lower,ci_upper\n";
  const size_t total = c.table.rows.size(), step = std::max<size_t>(1, total / 300);
  uint64_t last_counted = 0;
  for (size_t i = 0; i < total; ++i) {
    t.add(c.table.rows[i].trial, c.table.rows[i].outcome, c.table.rows[i].weight);
    const CampaignState& s = t.state();
    if (s.counted == 0 || s.counted == last_counted || (i % step != 0 && i + 1 != total)) continue;
    last_counted = s.counted;
    const CampaignIntervals intervals = campaign_intervals(s, c.rule.confidence);
    const ProportionInterval& iv = intervals.of_estimate(s);
    f << s.counted << "," << g17(s.estimate()) << "," << g17(iv.lower) << "," << g17(iv.upper) << "\n";
  }
  if (last_counted == 0) return Status::error("no counted trial to draw");
  f.close();
  if (!f) return Status::error(csv + ": cannot write");
  const std::string interval =
      percent(c.rule.confidence) + " " +
      (c.rule.importance ? "normal interval (weighted)" : "Clopper-Pearson interval");
  return run_figure_script({"estimate", "--data", csv, "--interval", interval, "--title",
                            c.name + ": failure probability vs trials", "--out", base});
}

// The out-of-fold ROC curve (in-sample without cross-validation): `base`.csv
// (false_positive_rate,true_positive_rate), drawn to `base`.svg and `base`.png.
Status draw_roc(const Campaign& c, const AttributionResult& a, const std::string& base) {
  auto curve = roc_curve(a.scores, a.labels);
  if (!curve.ok()) return Status::error(curve.error());
  const std::string csv = base + ".csv";
  std::ofstream f(csv);
  f << "false_positive_rate,true_positive_rate\n";
  for (const RocPoint& p : curve.value())
    f << g17(p.false_positive_rate) << "," << g17(p.true_positive_rate) << "\n";
  f.close();
  if (!f) return Status::error(csv + ": cannot write");
  const std::string label =
      a.cv_auc ? "out-of-fold, AUC " + f4(*a.cv_auc) : "in-sample, AUC " + f4(a.in_sample_auc);
  return run_figure_script({"roc", "--data", csv, "--auc-label", label, "--title",
                            c.name + ": ROC of the attribution model", "--out", base});
}

// What a re-run of a trial gave, beside what trials.csv holds.
struct Rerun {
  std::string outcome;  // "failure" | "success" | "unscored"
  std::string digest;
};

// Re-runs trial `trial` with recording (and its outcome.csv) and plots it to `base`.svg and `base`.png; the
// title states the re-run's outcome and digest.
Status plot_trial(const Campaign& c, uint64_t trial, const std::string& flotillad, const std::string& run_dir,
                  const std::string& base, Rerun& rerun) {
  Scenario s;
  std::vector<std::string> errors;
  load_scenario(c.params.scenario_path, c.params.sets, s, errors);
  if (!errors.empty()) return Status::error(errors.front());
  unpace(s);  // the pace cannot change a lockstep trial
  TrialInputs inputs;
  std::vector<ResolvedVehicle> vehicles;
  if (c.params.proposal.empty()) {
    if (Status st = draw_trial_inputs(s, c.params.seed, trial, inputs); !st.ok()) return st;
  } else {
    // An importance-sampling campaign: the inputs came from its proposal.
    std::vector<InputSpec> specs;
    if (Status st = scenario_input_specs(s, specs); !st.ok()) return st;
    std::string text;
    for (const std::string& line : c.params.proposal) text += line + "\n";
    auto p = parse_proposal(specs, text, c.dir + "/campaign.json");
    if (!p.ok()) return Status::error(p.error());
    double weight = 0;
    if (Status st = draw_weighted_inputs(s, c.params.seed, trial, p.value(), inputs, weight); !st.ok())
      return st;
  }
  if (Status st = resolve_vehicles(s, inputs, vehicles); !st.ok()) return st;
  std::error_code ec;
  fs::remove_all(run_dir, ec);
  fs::create_directories(run_dir, ec);
  MissionResult r;
  if (Status st = run_mission(s, vehicles, LaunchOptions{flotillad, run_dir, true, 0, nullptr}, r); !st.ok())
    return st;
  if (!r.ok) return Status::error("re-run of trial " + std::to_string(trial) + ": " + r.error);
  if (Status st = merge_recording(run_dir, vehicles); !st.ok()) return st;
  std::map<std::string, std::string> roles;
  for (const VehicleResult& v : r.vehicles) roles[v.id] = v.role;
  if (Status st = write_outcome_csv(run_dir, roles, s.outcome, r.outcome); !st.ok()) return st;
  rerun.outcome = !r.outcome ? "unscored" : r.outcome->failed ? "failure" : "success";
  rerun.digest = r.digest;
  const std::string title = c.name + " trial " + std::to_string(trial) + " seed " +
                            std::to_string(c.params.seed) + ": re-run " + rerun.outcome + ", digest " +
                            rerun.digest.substr(0, 8);
  return plot_trajectories(run_dir, base, title);
}

}  // namespace

Status write_campaign_report(const ReportOptions& options, std::vector<std::string>& notes) {
  std::vector<Campaign> campaigns(options.dirs.size());
  for (size_t i = 0; i < options.dirs.size(); ++i) {
    if (Status s = load(options.dirs[i], campaigns[i]); !s.ok()) return s;
  }
  const fs::path md(options.out_md);
  const fs::path base = md.has_parent_path() ? md.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(base / "figures", ec);
  if (ec) return Status::error((base / "figures").string() + ": cannot create: " + ec.message());

  std::string o = "# Verification report\n\n";
  o += "## Table I: failure probability per condition\n\n";
  bool any_paper = false;
  for (const Campaign& c : campaigns) any_paper = any_paper || c.scenario.paper_failure_rate.has_value();
  o += "| condition | scenario | method | failure rate | CI | CI (Wilson) | trials | failures | errors | "
       "decision |";
  o += any_paper ? " paper |\n|---|---|---|---|---|---|---|---|---|---|---|\n"
                 : "\n|---|---|---|---|---|---|---|---|---|---|\n";
  bool any_importance = false;
  for (const Campaign& c : campaigns) {
    const ProportionInterval& ci = c.intervals.of_estimate(c.state);
    any_importance = any_importance || c.rule.importance;
    o +=
        "| " + c.name + " | " + fs::path(c.params.scenario_path).filename().string() + " | " +
        (c.rule.importance ? "importance" : "crude") + " | " + g4(c.state.estimate()) + " | [" +
        g4(ci.lower) + ", " + g4(ci.upper) + "] | " +
        (c.rule.importance ? std::string("n/a")
                           : "[" + f4(c.intervals.wilson.lower) + ", " + f4(c.intervals.wilson.upper) + "]") +
        " | " + std::to_string(c.state.counted) + " | " + std::to_string(c.state.failures) + " | " +
        std::to_string(c.state.errors) + " | " + c.state.decision() + " |";
    if (any_paper) {
      const auto& paper = c.scenario.paper_failure_rate;
      o += " " +
           (paper ? g4(*paper) +
                        (c.scenario.paper_reference.empty() ? "" : " (" + c.scenario.paper_reference + ")")
                  : std::string("-")) +
           " |";
    }
    o += "\n";
  }
  if (any_paper)
    o +=
        "\nThe paper column is the figure the scenario's paper.failure_rate quotes (docs/PAPER.md); with few "
        "or no failures, compare the paper's figure with the upper end of the CI, the rate this campaign "
        "can still not exclude.\n";
  o += "\nConfidence " + f4(campaigns.front().rule.confidence) +
       "; CI is Clopper-Pearson for crude Monte Carlo";
  if (any_importance)
    o += " and the normal approximation of the weighted estimate for importance sampling (its trials are "
         "drawn "
         "from a fitted proposal and weighed by their likelihood ratio; Wilson does not apply)";
  o += "; trials are consumed in index order, errors are left out of the estimate unless the rule says "
       "errors-as-failures.\n";

  for (const Campaign& c : campaigns) {
    o += "\n## " + c.name + "\n\n";
    o += "Scenario `" + shown_path(c.params.scenario_path) + "`, seed " + std::to_string(c.params.seed) +
         ", rule `" + c.params.rule + "`" +
         (c.params.sets.empty() ? "" : ", " + std::to_string(c.params.sets.size()) + " --set overrides") +
         ".\n\n";
    if (c.rule.importance) {
      const ImportanceTally& w = c.state.weighted;
      o += "Importance sampling: relative error " + f4(w.relative_error(c.rule.confidence)) +
           ", effective sample size " + g4(w.effective_sample_size()) + " of " + std::to_string(w.trials) +
           ", among failures " + g4(w.failure_effective_sample_size()) + " of " + std::to_string(w.failures) +
           (w.failure_effective_sample_size() < 30 ? " (**few: the interval is not to be trusted**)" : "") +
           ". Proposal:\n\n```\n";
      for (const std::string& line : c.params.proposal) o += line + "\n";
      o += "```\n\n";
    }
    const std::string estimate = "figures/" + c.name + "-estimate";
    if (Status s = draw_estimate(c, (base / estimate).string()); s.ok()) {
      o += figure_link("estimate vs trials", estimate, estimate + ".csv");
    } else {
      notes.push_back(c.name + ": estimate figure: " + s.message());
    }
    o += "### Table II: input attribution\n\n";
    AttributionResult a;
    AttributionOptions attribution;
    attribution.inputs = c.scenario.attribute_inputs;
    if (!attribution.inputs.empty()) {
      o += "Inputs (attribute.inputs):";
      for (const std::string& name : attribution.inputs) o += " " + name;
      o += ".\n\n";
    }
    if (Status s = attribute_failures(c.table, attribution, a); !s.ok()) {
      o += "Not available: " + s.message() + "\n\n";
      notes.push_back(c.name + ": attribution: " + s.message());
    } else {
      o += "| term | beta | se | z | p |\n|---|---|---|---|---|\n";
      for (size_t i = 0; i < a.fit.names.size(); ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        char row[200];
        std::snprintf(row, sizeof(row), "| %s | %.4f | %.4f | %.3f | %.3g |\n", a.fit.names[i].c_str(),
                      a.fit.coefficients(k), a.fit.standard_errors(k), a.fit.z_values(k), a.fit.p_values(k));
        o += row;
      }
      o += "\nIn-sample AUC " + f4(a.in_sample_auc) + ", cross-validated AUC " +
           (a.cv_auc ? f4(*a.cv_auc) : "n/a (" + a.cv_error + ")") +
           (c.scenario.paper_cv_auc ? " (the paper: " + f4(*c.scenario.paper_cv_auc) + ")" : std::string()) +
           "; " + std::to_string(a.removed.size()) + " terms removed by backward elimination.";
      if (!a.fit.warning.empty()) o += " Warning: " + a.fit.warning + ".";
      for (const std::string& why : a.distrust) o += " **Not to be trusted: " + why + ".**";
      o += "\n\n";
      const std::string roc = "figures/" + c.name + "-roc";
      if (Status rs = draw_roc(c, a, (base / roc).string()); rs.ok()) {
        o += figure_link("ROC", roc, roc + ".csv");
      } else {
        notes.push_back(c.name + ": ROC figure: " + rs.message());
      }
    }
    const auto first = std::find_if(c.table.rows.begin(), c.table.rows.end(),
                                    [](const TrialRecord& r) { return r.outcome == TrialOutcome::kFailure; });
    if (first == c.table.rows.end()) {
      o += "No failing trial to plot.\n";
    } else if (options.trajectories) {
      const std::string figure = "figures/" + c.name + "-trial-" + std::to_string(first->trial);
      const std::string run_dir =
          (base / "figures" / (c.name + "-trial-" + std::to_string(first->trial))).string();
      Rerun rerun;
      if (Status s = plot_trial(c, first->trial, options.flotillad, run_dir, (base / figure).string(), rerun);
          s.ok()) {
        std::string sets;
        for (const std::string& set : c.params.sets) sets += " --set " + shell_word(set);
        o += "First failing trial " + std::to_string(first->trial) + " (`flotilla sil " +
             shown_path(c.params.scenario_path) + sets + " --trial " + std::to_string(first->trial) +
             " --seed " + std::to_string(c.params.seed) + "`), re-run for this figure: " + rerun.outcome +
             ", digest `" + rerun.digest + "`";
        if (first->digest.empty()) {
          o += " (trials.csv has no digest to compare with: written by an older flotilla).";
        } else if (rerun.outcome == "failure" && rerun.digest == first->digest) {
          o += ", the same as in trials.csv.";
        } else {
          o += ". **The re-run differs from trials.csv** (failure, digest `" + first->digest +
               "`): the trial did not repeat, so the figure is not the trial that was counted "
               "(docs/VERIFY.md, "
               "\"Deterministic trials\").";
          notes.push_back(c.name + ": trial " + std::to_string(first->trial) +
                          " did not repeat on re-run (digest " + rerun.digest + ", trials.csv " +
                          first->digest + ")");
        }
        o += "\n\n" + figure_link("trial", figure, figure + "/poses.csv, " + figure + "/outcome.csv");
      } else {
        o += "First failing trial " + std::to_string(first->trial) + ": re-run failed (" + s.message() +
             ").\n";
        notes.push_back(c.name + ": trajectory: " + s.message());
      }
    }
  }
  std::ofstream f(options.out_md);
  f << o;
  if (!f) return Status::error(options.out_md + ": cannot write");
  return Status();
}

}  // namespace flotilla::verify
