#include "verify/campaign/campaign_runner.h"

#include "verify/campaign/resume_check.h"

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace flotilla::verify {
namespace {

using Clock = std::chrono::steady_clock;

// State shared by the workers, guarded by `mu`.
struct Shared {
  std::mutex mu;
  std::condition_variable changed;
  CampaignTracker tracker;  // keyed by tracker_key(): a shard's own trials are 0, 1, 2, ... to it
  uint64_t rows = 0;        // rows in trials.csv (kept as counts only: memory stays flat over a campaign)
  CampaignState tally;      // every row counted regardless of order (a shard's state)
  TrialCsvAppender csv;
  uint64_t next = 0;  // next candidate trial index
  uint64_t trials_run = 0;
  uint64_t ticks = 0, overruns = 0;  // summed over the trials run
  unsigned running = 0, alive = 0;
  Status write_error;
  std::vector<std::unique_ptr<std::atomic<bool>>> cancel;  // per worker
  std::vector<uint64_t> current;                           // per worker: its trial, or UINT64_MAX
  explicit Shared(const CampaignRule& rule) : tracker(rule) {}
};

bool stop_dispatch(const CampaignConfig& c, const Shared& sh) {
  if (!sh.write_error.ok()) return true;
  if (c.interrupt != nullptr && c.interrupt->load()) return true;
  return c.shard.count == 1 && sh.tracker.state().done();
}

CampaignState current_state(const CampaignConfig& c, const Shared& sh) {
  return c.shard.count == 1 ? sh.tracker.state() : sh.tally;
}

// The tracker's index of an owned trial: the trial itself, or for shard I/N its rank among the shard's
// trials (I, I+N, I+2N, ... -> 0, 1, 2, ...), so the tracker's prefix advances and forgets consumed ones.
uint64_t tracker_key(const CampaignConfig& c, uint64_t trial) {
  return c.shard.count == 1 ? trial : trial / c.shard.count;
}

void worker(const CampaignConfig& c, Shared& sh, size_t me) {
  for (;;) {
    uint64_t trial = 0;
    {
      std::lock_guard lock(sh.mu);
      while (sh.next < c.rule.max_trials &&
             (!c.shard.owns(sh.next) || sh.tracker.has(tracker_key(c, sh.next))))
        ++sh.next;
      if (stop_dispatch(c, sh) || sh.next >= c.rule.max_trials) break;
      trial = sh.next++;
      sh.current[me] = trial;
      ++sh.running;
    }
    bool cancelled = false;
    TrialRecord r = run_trial(c.scenario, c.params.seed, trial, c.env, sh.cancel[me].get(), cancelled);
    std::lock_guard lock(sh.mu);
    --sh.running;
    sh.current[me] = UINT64_MAX;
    if (!cancelled) {
      if (Status s = sh.csv.append(r); !s.ok()) {
        sh.write_error = s;
      } else {
        sh.tracker.add(tracker_key(c, r.trial), r.outcome, r.weight);
        tally_row(sh.tally, r.outcome, c.rule.errors_as_failures, r.weight);
        ++sh.rows;
        ++sh.trials_run;
        sh.ticks += r.ticks;
        sh.overruns += r.overruns;
        if (c.shard.count == 1 && sh.tracker.state().done()) {
          for (size_t w = 0; w < sh.current.size(); ++w) {
            if (sh.current[w] != UINT64_MAX && sh.current[w] >= sh.tracker.state().prefix_trials)
              sh.cancel[w]->store(true);
          }
        }
      }
    }
    sh.changed.notify_all();
  }
  std::lock_guard lock(sh.mu);
  --sh.alive;
  sh.changed.notify_all();
}

}  // namespace

Status run_campaign(const CampaignConfig& config,
                    const std::function<void(const CampaignProgress&)>& progress, CampaignResult& out) {
  out = CampaignResult{};
  const auto t0 = Clock::now();
  CampaignConfig c = config;
  if (c.jobs == 0) c.jobs = 1;
  std::error_code ec;
  std::filesystem::create_directories(c.out_dir + "/trials", ec);
  if (ec) return Status::error(c.out_dir + ": cannot create: " + ec.message());
  c.env.trials_dir = c.out_dir + "/trials";

  CampaignParams existing;
  bool found = false;
  if (Status s = read_campaign_params(c.out_dir, existing, found); !s.ok()) return s;
  if (found) {
    if (Status s = check_same_campaign(c.out_dir, existing, c.params, false); !s.ok()) return s;
  } else if (Status s = write_campaign_params(c.out_dir, c.params); !s.ok()) {
    return s;
  }

  const std::string csv_path = c.out_dir + "/trials.csv";
  TrialTable table;
  if (Status s = read_trials_csv(csv_path, table); !s.ok()) return s;
  if (Status s = check_resumed_rows(csv_path, table, c.scenario, c.params.seed, c.env.proposal); !s.ok())
    return s;
  Shared sh(c.rule);
  sh.tally.importance = c.rule.importance;
  for (TrialRecord& r : table.rows) {
    if (!c.shard.owns(r.trial))
      return Status::error(csv_path + ": trial " + std::to_string(r.trial) + " does not belong to shard " +
                           c.shard.text());
    if (sh.tracker.add(tracker_key(c, r.trial), r.outcome, r.weight)) {  // (no duplicates: checked above)
      tally_row(sh.tally, r.outcome, c.rule.errors_as_failures, r.weight);
      ++sh.rows;
    }
  }
  if (Status s = sh.csv.open(csv_path, c.params.inputs, table); !s.ok()) return s;

  sh.alive = c.jobs;
  for (unsigned j = 0; j < c.jobs; ++j) {
    sh.cancel.push_back(std::make_unique<std::atomic<bool>>(false));
    sh.current.push_back(UINT64_MAX);
  }
  out.already_done = stop_dispatch(c, sh);
  std::vector<std::thread> threads;
  for (unsigned j = 0; j < c.jobs; ++j) threads.emplace_back(worker, std::cref(c), std::ref(sh), j);

  auto snapshot = [&](bool final) {
    CampaignProgress p;
    p.state = current_state(c, sh);
    p.rows = sh.rows;
    p.trials_run = sh.trials_run;
    p.running = sh.running;
    p.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
    p.final = final;
    return p;
  };
  {
    std::unique_lock lock(sh.mu);
    auto last = Clock::now();
    while (sh.alive > 0) {
      sh.changed.wait_for(lock, std::chrono::milliseconds(50));
      if (c.interrupt != nullptr && c.interrupt->load()) {
        for (auto& a : sh.cancel) a->store(true);
      }
      if (progress && std::chrono::duration<double>(Clock::now() - last).count() >= c.progress_period_s) {
        last = Clock::now();
        const CampaignProgress p = snapshot(false);
        lock.unlock();
        progress(p);
        lock.lock();
      }
    }
  }
  for (std::thread& t : threads) t.join();

  const CampaignProgress p = snapshot(true);
  if (progress) progress(p);
  out.state = p.state;
  out.interrupted = c.interrupt != nullptr && c.interrupt->load();
  out.run.rows = p.rows;
  out.run.trials_run = p.trials_run;
  out.run.wall_s = p.elapsed_s;
  out.run.trials_per_s = p.elapsed_s > 0 ? static_cast<double>(p.trials_run) / p.elapsed_s : 0;
  out.run.jobs = c.jobs;
  out.run.overrun_fraction =
      sh.ticks > 0 ? static_cast<double>(sh.overruns) / static_cast<double>(sh.ticks) : 0;
  if (!sh.write_error.ok()) return sh.write_error;
  return write_campaign_summary(c.out_dir, campaign_summary_json(c.params, out.state, c.rule, out.run));
}

}  // namespace flotilla::verify
