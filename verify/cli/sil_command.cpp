#include "verify/cli/sil_command.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "hal/number_text.h"
#include "verify/sil/figure_script.h"
#include "verify/sil/fleet_launcher.h"
#include "verify/sil/mission_scoring.h"
#include "verify/sil/outcome_file.h"
#include "verify/sil/recording.h"
#include "verify/sil/scenario.h"
#include "verify/sil/trajectory_plot.h"
#include "verify/sil/trial_setup.h"

namespace flotilla::verify {
namespace {

std::atomic<bool> g_interrupt{false};
void on_interrupt(int) {
  g_interrupt = true;
}

constexpr const char* kSilUsage =
    "usage: flotilla sil SCENARIO.conf [--set key=value]... [--out DIR] [--trial K] [--seed S]\n"
    "                    [--proposal FILE] [--no-record] [--flotillad PATH]\n"
    "Runs one flotillad process per vehicle of the scenario on loopback, for mission.duration_s simulated\n"
    "seconds, records poses and knowledge deltas in DIR (default out/sil/<scenario>) and prints a summary.\n"
    "--trial K --seed S draws the scenario's random inputs exactly as trial K of a campaign with seed S\n"
    "(--proposal FILE: of an importance-sampling campaign with that proposal, e.g. DIR/proposal.txt).\n"
    "Exit codes: 0 the mission ran, 1 it failed to run (crash, timeout), 2 usage or scenario errors.\n";

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}

// What failed, when and between whom, e.g. "failure=collision at_s=7.7 vehicles=vip+p3 (pairs that came
// within the collision distance: vip+p3 vip+p2)" or "failure=picture at_s=41.3 (2.0 s exposed in a row)".
std::string failure_line(const algorithms::MissionOutcome& m, const MissionResult& r) {
  std::map<std::string, std::string> roles;
  for (const VehicleResult& v : r.vehicles) roles[v.id] = v.role;
  const std::string kind = algorithms::failure_kind(m);
  const std::string pairs = collided_pair_names(roles, m);
  std::string line = "failure=" + kind + " at_s=" + fmt("%.1f", m.first_failure_s.value_or(0));
  if (kind != "picture") {
    // collided_pairs is in order of first contact: the first pair is the one that failed the mission.
    line += " vehicles=" + pairs.substr(0, pairs.find(' '));
    if (m.collided_pairs.size() > 1)
      line += " (pairs that came within the collision distance: " + pairs + ")";
  } else {
    line += " (" + fmt("%.1f", m.longest_exposure_s) + " s exposed in a row at most)";
    if (!pairs.empty()) line += " unscored collisions: " + pairs;
  }
  return line;
}

std::string summary_text(const Scenario& s, const TrialInputs& inputs, const MissionResult& r) {
  std::ostringstream o;
  o << "mission " << s.name << ": " << r.vehicles.size() << " vehicles, " << fmt("%.1f", r.sim_seconds)
    << " simulated s in " << fmt("%.2f", r.wall_seconds) << " s wall ("
    << fmt("%.1f", r.wall_seconds > 0 ? r.sim_seconds / r.wall_seconds : 0) << " sim s per wall s)\n";
  if (!inputs.values.empty()) {
    o << "inputs (seed " << inputs.seed << ", trial " << inputs.trial << "):";
    for (const auto& [name, v] : inputs.values) o << " " << name << "=" << v.text();
    o << "\n";
  }
  o << "vehicle       role          exit  ticks  overruns  knows_all\n";
  for (const VehicleResult& v : r.vehicles) {
    char line[160];
    std::snprintf(line, sizeof(line), "%-13s %-13s %4d %6llu %9llu  %s\n", v.id.c_str(), v.role.c_str(),
                  v.exit_code, static_cast<unsigned long long>(v.ticks),
                  static_cast<unsigned long long>(v.overruns), v.knows_everyone ? "yes" : "NO");
    o << line;
  }
  o << "overrun_fraction="
    << fmt("%.5f", r.ticks > 0 ? static_cast<double>(r.overruns) / static_cast<double>(r.ticks) : 0) << "\n";
  if (r.outcome) {
    const auto& m = *r.outcome;
    o << "outcome=" << (m.failed ? "failure" : "success")
      << " covered_fraction=" << fmt("%.4f", m.covered_fraction)
      << " exposed_s=" << fmt("%.1f", m.exposed_time_s) << " in_range_s=" << fmt("%.1f", m.in_range_time_s)
      << " longest_exposure_s=" << fmt("%.1f", m.longest_exposure_s)
      << " first_failure_s=" << (m.first_failure_s ? fmt("%.1f", *m.first_failure_s) : std::string("none"))
      << " min_separation_m=" << fmt("%.2f", m.min_separation_m) << " collisions=" << m.collision_count
      << "\n";
    if (m.failed) o << failure_line(m, r) << "\n";
  } else if (!r.ok) {
    o << "outcome=error\n";  // cut short: neither a success nor a failure (the reason is on status=)
  }
  if (r.ok && r.outcome) o << "digest=" << r.digest << "\n";
  o << "status=" << (r.ok ? "ok" : "error") << (r.error.empty() ? "" : " (" + r.error + ")") << "\n";
  return o.str();
}

}  // namespace

std::string executable_dir() {
  char buf[4096];
  ssize_t n = ::readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return ".";
  std::string path(buf, static_cast<size_t>(n));
  return path.substr(0, path.find_last_of('/'));
}

int run_sil_command(const std::vector<std::string>& args) {
  std::string scenario_path, out_dir, proposal_path, flotillad = executable_dir() + "/flotillad";
  std::vector<std::string> sets;
  uint64_t trial = 0, seed = 1;
  bool record = true;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& into) {
      if (i + 1 >= args.size()) return false;
      into = args[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") {
      std::fputs(kSilUsage, stdout);
      return 0;
    } else if (a == "--set" && value(v)) {
      sets.push_back(v);
    } else if (a == "--out" && value(out_dir)) {
    } else if (a == "--flotillad" && value(flotillad)) {
    } else if (a == "--proposal" && value(proposal_path)) {
    } else if ((a == "--trial" || a == "--seed") && value(v)) {
      const std::optional<uint64_t> n = hal::parse_unsigned(v);
      if (!n) {
        std::fprintf(stderr, "flotilla sil: %s: \"%s\" is not a whole number from 0 to 2^64 - 1\n", a.c_str(),
                     v.c_str());
        return 2;
      }
      (a == "--trial" ? trial : seed) = *n;
    } else if (a == "--no-record") {
      record = false;
    } else if (!a.starts_with("-") && scenario_path.empty()) {
      scenario_path = a;
    } else {
      std::fprintf(stderr, "flotilla sil: unexpected argument '%s'\n%s", a.c_str(), kSilUsage);
      return 2;
    }
  }
  if (scenario_path.empty()) {
    std::fputs(kSilUsage, stderr);
    return 2;
  }
  Scenario scenario;
  std::vector<std::string> errors;
  load_scenario(scenario_path, sets, scenario, errors);
  TrialInputs inputs;
  std::vector<ResolvedVehicle> vehicles;
  double weight = 1;
  if (errors.empty() && !proposal_path.empty()) {
    std::vector<InputSpec> specs;
    std::ifstream f(proposal_path);
    std::stringstream text;
    text << f.rdbuf();
    if (!f) {
      errors.push_back("--proposal: cannot read " + proposal_path);
    } else if (Status s = scenario_input_specs(scenario, specs); !s.ok()) {
      errors.push_back(scenario_path + ": " + s.message());
    } else if (auto p = parse_proposal(specs, text.str(), proposal_path); !p.ok()) {
      errors.push_back(p.error());
    } else if (Status d = draw_weighted_inputs(scenario, seed, trial, p.value(), inputs, weight); !d.ok()) {
      errors.push_back(d.message());
    }
  } else if (errors.empty()) {
    if (Status s = draw_trial_inputs(scenario, seed, trial, inputs); !s.ok())
      errors.push_back(scenario_path + ": " + s.message());
  }
  if (errors.empty()) {
    if (Status s = resolve_vehicles(scenario, inputs, vehicles); !s.ok())
      errors.push_back(scenario_path + ": " + s.message());
  }
  if (errors.empty()) errors = check_fleet_config(scenario, vehicles);
  if (!errors.empty()) {
    for (const std::string& e : errors) std::fprintf(stderr, "flotilla sil: %s\n", e.c_str());
    return 2;
  }
  if (out_dir.empty()) {
    out_dir = "out/sil/" + scenario.name;
    ::mkdir("out", 0755);
    ::mkdir("out/sil", 0755);
  }

  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  LaunchOptions options{flotillad, out_dir, record, 0, &g_interrupt};
  MissionResult result;
  if (Status s = run_mission(scenario, vehicles, options, result); !s.ok()) {
    std::fprintf(stderr, "flotilla sil: %s\n", s.message().c_str());
    return 1;
  }
  std::string text = summary_text(scenario, inputs, result);
  if (!proposal_path.empty()) text += "weight=" + fmt("%.17g", weight) + "\n";
  if (record) {  // after Ctrl-C or a crash too: what was recorded up to there
    size_t rows = 0;
    if (Status s = merge_recording(out_dir, vehicles, &rows); s.ok()) {
      text += "recording=" + out_dir + "/poses.csv (" + std::to_string(rows) + " rows)\n";
    } else {
      text += "recording: " + s.message() + "\n";
    }
    // How it was scored, for `flotilla plot` (none for a mission cut short: a stale file is removed).
    std::map<std::string, std::string> roles;
    for (const VehicleResult& v : result.vehicles) roles[v.id] = v.role;
    if (Status s = write_outcome_csv(out_dir, roles, scenario.outcome, result.outcome); !s.ok())
      text += "recording: " + s.message() + "\n";
  }
  std::fputs(text.c_str(), stdout);
  std::ofstream(out_dir + "/summary.txt") << text;
  return result.ok ? 0 : 1;
}

int run_plot_command(const std::vector<std::string>& args) {
  std::string dir, out, title;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      std::puts(
          "usage: flotilla plot DIR [--out FILE] [--title TEXT]\n"
          "Draws the recorded true trajectories of DIR/poses.csv, with the failure of DIR/outcome.csv when\n"
          "present, as FILE.svg and FILE.png (default DIR/mission; a .png or .svg ending is dropped). The "
          "figure\n"
          "is drawn by matplotlib (python3-matplotlib) running verify/plot/flotilla_figures.py; "
          "FLOTILLA_PYTHON\n"
          "and FLOTILLA_PLOT_SCRIPT override the interpreter and the script.");
      return 0;
    } else if (args[i] == "--out" && i + 1 < args.size()) {
      out = args[++i];
    } else if (args[i] == "--title" && i + 1 < args.size()) {
      title = args[++i];
    } else if (dir.empty() && !args[i].starts_with("-")) {
      dir = args[i];
    } else {
      std::fprintf(stderr, "flotilla plot: unexpected argument '%s'\n", args[i].c_str());
      return 2;
    }
  }
  if (dir.empty()) {
    std::fputs("usage: flotilla plot DIR [--out FILE] [--title TEXT]\n", stderr);
    return 2;
  }
  out = figure_base(out.empty() ? dir + "/mission" : out);
  if (title.empty()) title = dir;
  if (Status s = plot_trajectories(dir, out, title); !s.ok()) {
    std::fprintf(stderr, "flotilla plot: %s\n", s.message().c_str());
    return 1;
  }
  std::printf("plot=%s.svg\nplot=%s.png\n", out.c_str(), out.c_str());
  return 0;
}

}  // namespace flotilla::verify
