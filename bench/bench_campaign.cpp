// Macro benchmark of `flotilla verify`'s engine: trials per second of a campaign of a 6-vehicle, 300 s
// scenario with N trials in parallel, the CPU time per trial (harness and daemons), the loop overrun
// fraction (0 in lockstep, the default; without it a loaded machine skips ticks and runs other missions),
// and the harness's resident set size before, at trial 100, half way and after (it must stay flat: no leak
// per trial). Prints trials_per_s=<N> cpu_s_per_trial=<N> overrun_fraction=<N> rss_before_kb=<N>
// rss_at_100_kb=<N> rss_mid_kb=<N> rss_after_kb=<N>. For the memory check over 10,000 trials use a short
// scenario, e.g. bench_campaign tests/verify_campaign/tiny-guard.conf --trials 10000 --jobs 4.
// Usage: bench_campaign [SCENARIO] [--trials N] [--jobs N] [--time-scale X] [--flotillad PATH]
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "verify/campaign/campaign_runner.h"

namespace {

long rss_kb() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::strtol(line.c_str() + 6, nullptr, 10);
  }
  return -1;
}

double cpu_s(int who) {
  rusage u{};
  ::getrusage(who, &u);
  auto s = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6;
  };
  return s(u.ru_utime) + s(u.ru_stime);
}

std::string self_dir() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  const std::string p(buf, n > 0 ? static_cast<size_t>(n) : 0);
  return p.substr(0, p.find_last_of('/'));
}

}  // namespace

int main(int argc, char** argv) {
  using namespace flotilla::verify;
  using flotilla::Status;
  std::string scenario_path = std::string(FLOTILLA_SOURCE_DIR) + "/scenarios/paparazzi-line.conf";
  std::string flotillad = self_dir() + "/flotillad", time_scale = "1000";
  uint64_t trials = 24, jobs = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--trials" && i + 1 < argc) {
      trials = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--jobs" && i + 1 < argc) {
      jobs = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--time-scale" && i + 1 < argc) {
      time_scale = argv[++i];
    } else if (a == "--flotillad" && i + 1 < argc) {
      flotillad = argv[++i];
    } else if (a[0] != '-') {
      scenario_path = a;
    } else {
      std::fprintf(stderr, "usage: bench_campaign [SCENARIO] [--trials N] [--jobs N] [--time-scale X]\n");
      return 2;
    }
  }
  const std::vector<std::string> sets = {"mission.time_scale=" + time_scale};
  CampaignConfig c;
  std::vector<std::string> errors;
  load_scenario(scenario_path, sets, c.scenario, errors);
  if (!errors.empty()) {
    std::fprintf(stderr, "bench_campaign: %s\n", errors.front().c_str());
    return 2;
  }
  RuleFlags flags;
  flags.trials = trials;
  c.rule = make_campaign_rule(flags).value();
  if (Status s = describe_scenario(scenario_path, sets, c.params); !s.ok()) return 2;
  c.params.rule = c.rule.describe();
  for (const auto& [name, spec] : c.scenario.inputs) c.params.inputs.push_back(name);
  c.jobs = static_cast<unsigned>(jobs);
  c.env.flotillad = flotillad;
  c.out_dir =
      (std::filesystem::temp_directory_path() / ("bench-campaign-" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(c.out_dir);
  const long before = rss_kb();
  const double cpu_before = cpu_s(RUSAGE_SELF) + cpu_s(RUSAGE_CHILDREN);
  long at_100 = -1, mid = -1;
  CampaignResult r;
  auto progress = [&](const CampaignProgress& p) {
    if (at_100 < 0 && p.trials_run >= 100) at_100 = rss_kb();
    if (mid < 0 && p.trials_run >= trials / 2) mid = rss_kb();
  };
  c.progress_period_s = 0.2;
  if (Status s = run_campaign(c, progress, r); !s.ok()) {
    std::fprintf(stderr, "bench_campaign: %s\n", s.message().c_str());
    return 1;
  }
  const long after = rss_kb();
  const double cpu = cpu_s(RUSAGE_SELF) + cpu_s(RUSAGE_CHILDREN) - cpu_before;
  std::printf(
      "scenario=%s vehicles=%zu duration_s=%g time_scale=%s jobs=%llu trials=%llu errors=%llu "
      "failures=%llu wall_s=%.2f\n",
      c.scenario.name.c_str(), c.scenario.vehicles.size(), c.scenario.duration_s, time_scale.c_str(),
      static_cast<unsigned long long>(jobs), static_cast<unsigned long long>(r.run.trials_run),
      static_cast<unsigned long long>(r.state.errors), static_cast<unsigned long long>(r.state.failures),
      r.run.wall_s);
  std::printf("rss_before_kb=%ld rss_at_100_kb=%ld rss_mid_kb=%ld rss_after_kb=%ld\n", before, at_100, mid,
              after);
  std::printf("cpu_s_per_trial=%.3f overrun_fraction=%.4f\n",
              r.run.trials_run > 0 ? cpu / static_cast<double>(r.run.trials_run) : 0.0,
              r.run.overrun_fraction);
  std::printf("trials_per_s=%.3f\n", r.run.trials_per_s);
  if (r.state.errors > 0) {
    // Why: the distinct error messages (up to the first ':' after the vehicle), with counts.
    std::map<std::string, int> why;
    std::ifstream csv(c.out_dir + "/trials.csv");
    std::string line;
    while (std::getline(csv, line)) {
      if (line.find(",error,") == std::string::npos) continue;
      const std::string last = line.substr(line.find_last_of(',') + 1);
      ++why[last.substr(0, 240)];
    }
    for (const auto& [text, n] : why) std::printf("error x%d: %s\n", n, text.c_str());
  }
  std::filesystem::remove_all(c.out_dir);
  return 0;
}
