#include "daemon/daemon.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <sstream>

#include "algorithms/algorithm_factory.h"
#include "daemon/key_value_text.h"
#include "daemon/log.h"
#include "daemon/platform_factory.h"
#include "daemon/startup_check.h"
#include "flotilla/version.h"
#include "kb/snapshot.h"

namespace flotilla::daemon {
namespace {

// Lockstep: how long a tick waits for the previous tick's gossip still in the kernel before it goes on
// without it (and counts the tick in loop.lockstep_incomplete). Loopback delivers within microseconds; only
// a machine starved for seconds comes near this.
constexpr int kLockstepDeliveryWaitMs = 5000;

// How long the shell's `algorithm` waits for the loop to act on a request: under flotctl's default timeout
// (1000 ms), and several ticks at the default loop.hz.
constexpr int kAlgorithmSwitchWaitMs = 750;

double wall_s() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

// Reads one decimal CLOCK_MONOTONIC time in ns, ended by a newline or end of file, from `fd` (blocking).
Status read_epoch(int fd, const std::atomic<bool>& stop, int64_t& out) {
  std::string text;
  char c = 0;
  for (;;) {
    const ssize_t n = ::read(fd, &c, 1);
    if (n < 0 && errno == EINTR) {
      if (stop.load()) return Status::error("interrupted");
      continue;
    }
    if (n < 0) return Status::error(std::string("read: ") + std::strerror(errno));
    if (n == 0 || c == '\n') break;
    text.push_back(c);
    if (text.size() > 20) return Status::error("more than 20 characters before the newline");
  }
  ::close(fd);
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v <= 0)
    return Status::error("\"" + text + "\" is not a positive CLOCK_MONOTONIC time in ns");
  out = v;
  return Status();
}

}  // namespace

Daemon::Daemon(Config config, std::string config_path, std::vector<std::string> overrides, SignalFlags& flags)
    : config_(std::move(config)),
      config_path_(std::move(config_path)),
      overrides_(std::move(overrides)),
      flags_(flags),
      agent_id_(config_.text("agent.id")),
      timer_(config_.real("loop.hz"), config_.real("sim.time_scale")) {}

Daemon::~Daemon() {
  if (shell_) shell_->stop();
  if (transport_) transport_->stop();
}

Status Daemon::create(Config config, std::string config_path, std::vector<std::string> overrides,
                      SignalFlags& flags, std::unique_ptr<Daemon>& out) {
  std::unique_ptr<Daemon> d(
      new Daemon(std::move(config), std::move(config_path), std::move(overrides), flags));
  if (Status s = d->init(); !s.ok()) return s;
  out = std::move(d);
  return Status();
}

Status Daemon::init() {
  set_log_level(config_.text("log.level"));
  set_log_tag(agent_id_);
  kb_ = std::make_unique<kb::KnowledgeBase>(kb::writer_id_for(agent_id_));
  if (const int64_t fd = config_.integer("loop.lockstep_fd"); fd >= 0) {
    lockstep_.emplace();
    if (Status s = LockstepGate::attach(static_cast<int>(fd), *lockstep_); !s.ok()) {
      return Status::error("loop.lockstep_fd: " + s.message());
    }
  }

  const std::string state_dir = config_.text("state.dir");
  if (!state_dir.empty()) {
    if (::mkdir(state_dir.c_str(), 0700) != 0 && errno != EEXIST) {
      return Status::error("state.dir: cannot create " + state_dir + ": " + std::strerror(errno));
    }
    snapshot_path_ = state_dir + "/kb.snapshot";
    size_t loaded = 0;
    if (::access(snapshot_path_.c_str(), F_OK) == 0) {
      Status s = kb::load_snapshot(snapshot_path_, *kb_, &loaded);
      std::string kept;
      if (s.ok()) {
        log_info("loaded " + std::to_string(loaded) + " records from " + snapshot_path_);
      } else if (Status q = kb::quarantine_snapshot(snapshot_path_, kept); q.ok()) {
        // A bad snapshot must not keep the boat from starting, nor be overwritten by the next save.
        log_warn("ignoring snapshot: " + s.message() + "; kept as " + kept);
      } else {
        log_error("ignoring snapshot: " + s.message() + "; " + q.message() +
                  ": snapshots are not saved in this run, so it is not overwritten");
        snapshot_path_.clear();
      }
    }
  }

  if (Status s = make_platform(config_, platform_); !s.ok()) return s;
  log_info("platform " + std::string(platform_->name()));

  std::unique_ptr<algorithms::Algorithm> start;
  algorithms::AlgorithmArgs args;
  for (auto& [k, v] : config_.with_prefix("algorithm.args.")) args.emplace(k, v);
  if (Status s = algorithms::make_algorithm(config_.text("algorithm"), args, start); !s.ok()) {
    return Status::error("algorithm: " + s.message());
  }
  selector_ = std::make_unique<AlgorithmSelector>(*kb_, agent_id_);
  selector_->install(std::move(start));

  const std::string prefix = "agent." + agent_id_ + ".";
  location_ = kb_->handle(prefix + "location");
  heading_ = kb_->handle(prefix + "heading");
  speed_ = kb_->handle(prefix + "speed");
  battery_ = kb_->handle(prefix + "battery");
  status_ = kb_->handle(prefix + "status");
  time_ = kb_->handle(prefix + "time");
  if (const int64_t fd = config_.integer("sil.truth_fd"); fd >= 0) {
    if (Status s = TruthChannel::open(static_cast<int>(fd), truth_channel_); !s.ok()) return s;
  }

  if (const std::string dir = config_.text("record.dir"); !dir.empty()) {
    if (Status s = Recorder::open(dir, recorder_); !s.ok()) return s;
  }

  if (config_.text("transport.mode") != "none") {
    kb::TransportConfig tc;
    if (Status s = transport_config_from(config_, tc); !s.ok()) return s;
    tc.log_warning = [](const std::string& m) { log_warn(m); };
    if (Status s = kb::GossipTransport::create(*kb_, tc, transport_); !s.ok())
      return Status::error("transport: " + s.message());
    if (lockstep_) {
      if (Status s = lockstep_->join(kb::writer_id_for(agent_id_)); !s.ok())
        return Status::error("loop.lockstep_fd: " + s.message());
    }
    if (recorder_) {
      transport_->set_observer([this](kb::GossipTransport::RecordEvent event, const kb::Record& r) {
        recorder_->delta(record_time_s_.load(), event, r);
      });
    }
  }
  if (config_.boolean("shell.enabled")) {
    ShellConfig sc;
    sc.bind_host = config_.text("shell.bind");
    sc.port = static_cast<uint16_t>(config_.integer("shell.port"));
    sc.allow_set = config_.boolean("shell.allow_set");
    sc.key_file = config_.text("transport.key_file");
    ShellHooks hooks;
    hooks.stats = [this] { return stats_text(); };
    hooks.owned_key = [this](std::string_view key) { return owned_key_reason(key); };
    hooks.switch_algorithm = [this](const std::string& name,
                                    const std::vector<std::pair<std::string, std::string>>& a) {
      return switch_algorithm_request(name, a);
    };
    if (Status s = ShellServer::create(*kb_, sc, std::move(hooks), shell_); !s.ok())
      return Status::error("shell: " + s.message());
  }
  send_period_s_ = 1.0 / config_.real("send.hz");
  snapshot_period_s_ = config_.real("snapshot.interval_s");
  stall_at_tick_ = static_cast<uint64_t>(config_.integer("debug.stall_at_tick"));
  comm_failsafe_ = CommFailsafe(config_.real("failsafe.comm_timeout_s"));
  publish_figures();
  return Status();
}

void Daemon::publish_figures() {
  const LoopFigures f{config_.real("loop.hz"), timer_.now_s(), comm_failsafe_.engaged(),
                      comm_failsafe_.trips()};
  std::lock_guard<std::mutex> guard(figures_mutex_);
  figures_ = f;
}

Status Daemon::switch_algorithm_request(const std::string& name,
                                        const std::vector<std::pair<std::string, std::string>>& args) {
  // Validate on the shell thread by building it, then hand it over through knowledge like any other request.
  algorithms::AlgorithmArgs checked(args.begin(), args.end());
  std::unique_ptr<algorithms::Algorithm> probe;
  if (Status s = algorithms::make_algorithm(name, checked, probe); !s.ok()) {
    log_warn("algorithm: shell request refused, the running algorithm stays: " + printable(s.message()));
    return s;
  }
  const std::string key = "agent." + agent_id_ + ".algorithm";
  for (const kb::Record& old : kb_->records(key + ".args."))
    (void)kb_->set(old.key, kb::Value(std::string()));
  for (const auto& [k, v] : args) {
    if (Status s = kb_->set(key + ".args." + k, kb::Value(v)); !s.ok()) return s;
  }
  if (Status s = kb_->set(key, kb::Value(name)); !s.ok()) return s;
  // Reply only once the loop has acted on it: the switch took effect, or the reason it did not.
  const std::optional<kb::Record> request = kb_->get_record(key);
  if (!request) return Status::error("algorithm: the request was deleted before the loop acted");
  const auto outcome = selector_->await(request->version, std::chrono::milliseconds(kAlgorithmSwitchWaitMs));
  if (!outcome) {
    return Status::error("algorithm: requested, but the loop did not take it up within " +
                         std::to_string(kAlgorithmSwitchWaitMs) + " ms (" + key + ".active says what runs)");
  }
  if (outcome->request != request->version)
    return Status::error("algorithm: superseded by a newer request for " + key + " before the loop acted");
  if (!outcome->switched) return Status::error(outcome->reason);
  return Status();
}

namespace {

// A backend's extra sensor values (hal=navio2's barometer, ...) as agent.{id}.<name>.
void publish_sensor_values(const hal::Platform& platform, const std::string& agent_id,
                           kb::KnowledgeBase& kb) {
  const std::vector<hal::SensorValue> values = platform.sensor_values();
  if (values.empty()) return;  // most backends (and every SIL tick): no key to build
  const std::string prefix = "agent." + agent_id + ".";
  for (const hal::SensorValue& v : values) {
    if (Status s = kb.set(prefix + std::string(v.name), kb::Value(v.value)); !s.ok()) log_warn(s.message());
  }
}

}  // namespace

void Daemon::publish_platform_state() {
  const hal::Pose pose = platform_->pose();
  kb_->set(location_,
           kb::Value(std::vector<double>{pose.position.x(), pose.position.y(), pose.position.z()}));
  kb_->set(heading_, pose.heading_rad);
  kb_->set(speed_, pose.speed_mps);
  kb_->set(battery_, platform_->battery_percent());
  if (kb_->get_int(status_) != static_cast<int64_t>(platform_->status())) {
    kb_->set(status_, static_cast<int64_t>(platform_->status()));
  }
  kb_->set(time_, timer_.now_s());
  publish_sensor_values(*platform_, agent_id_, *kb_);
  // A simulated vehicle's truth is kept for the monitor's own channel (send_knowledge()), not the KB.
  const std::optional<hal::Pose> truth = platform_->true_pose();
  if (truth) {
    last_truth_ = TruthRecord{timer_.now_s(), truth->position.x(), truth->position.y(), truth->heading_rad};
  }
  if (recorder_) recorder_->pose(timer_.now_s(), truth, pose);
}

// failsafe.comm_timeout_s: with no valid peer gossip for the timeout, stop the platform once and report true
// so tick() skips the algorithm until a peer is heard again.
bool Daemon::comm_failsafe_engaged(double now_s) {
  if (!comm_failsafe_.enabled()) return false;
  uint64_t peer_traffic = 0;
  if (transport_) {
    const kb::TransportCounters c = transport_->counters();
    peer_traffic = c.records_applied + c.records_stale + c.resync_requests_received;
  }
  const bool was = comm_failsafe_.engaged();
  const bool now_engaged = comm_failsafe_.update(now_s, peer_traffic);
  if (now_engaged && !was) {
    log_warn("failsafe: no peer knowledge for " + config_.text("failsafe.comm_timeout_s") +
             " s: platform stopped, algorithm paused");
    platform_->stop();
  } else if (!now_engaged && was) {
    log_info("failsafe: peers heard again, algorithm resumed");
  }
  return now_engaged;
}

// Gossips what changed since the last send and gives the monitor the truth of the same instant.
void Daemon::send_knowledge(double now_s) {
  transport_->send(now_s);
  if (truth_channel_ && last_truth_ && !truth_channel_->write(*last_truth_))
    log_warn("sil.truth_fd: the monitor's pipe is closed; truth is no longer sent");
}

void Daemon::tick() {
  const double now = timer_.now_s();
  record_time_s_.store(now);
  if (transport_ && lockstep_) {
    // Exactly what the fleet sent in the previous tick, in one order, whoever ran first.
    if (!transport_->receive_through(lockstep_->delivery_limits(), now, kLockstepDeliveryWaitMs)) {
      if (lockstep_incomplete_.fetch_add(1) == 0)
        log_warn("lockstep: a peer's gossip of the previous tick did not arrive within " +
                 std::to_string(kLockstepDeliveryWaitMs) + " ms; this run is not reproducible");
    }
  } else if (transport_) {
    (void)transport_->receive_pending();  // transport.receive=loop: what arrived since last tick
  }
  // monitor
  platform_->sense(now);
  publish_platform_state();
  // analyze, plan, execute (paused while the comm failsafe holds the vehicle still)
  selector_->poll();
  if (!comm_failsafe_engaged(now)) {
    algorithms::AlgorithmContext ctx{*kb_, *platform_, agent_id_, now};
    algorithms::Algorithm& a = selector_->current();
    a.analyze(ctx);
    a.plan(ctx);
    a.execute(ctx);
  }
  // knowledge
  if (transport_ && now >= next_send_s_) {
    send_knowledge(now);
    next_send_s_ = now + send_period_s_;
  }
  if (snapshot_period_s_ > 0 && now >= next_snapshot_s_) {
    if (next_snapshot_s_ > 0) save_snapshot_now();
    next_snapshot_s_ = now + snapshot_period_s_;
  }
  if (transport_ && lockstep_) {
    // The first later tick whose now_s() reaches next_send_s_ (as tick() will compute it): the gate lets
    // the fleet tick on without meeting until someone sends.
    int64_t n = std::max<int64_t>(1, static_cast<int64_t>(std::ceil((next_send_s_ - now) * timer_.hz())) - 1);
    while (timer_.time_after(n) < next_send_s_) ++n;
    while (n > 1 && timer_.time_after(n - 1) >= next_send_s_) --n;
    lockstep_->finish_tick(transport_->last_sequence_sent(), static_cast<uint64_t>(timer_.tick_index() + n));
  }
  publish_figures();
}

void Daemon::save_snapshot_now() {
  if (snapshot_path_.empty()) return;
  if (Status s = kb::save_snapshot(*kb_, snapshot_path_); !s.ok()) log_warn("snapshot: " + s.message());
}

void Daemon::reload() {
  if (config_path_.empty()) {
    log_warn("SIGHUP: no config file to re-read");
    return;
  }
  Config next;
  std::vector<std::string> errors;
  next.parse_file(config_path_, errors);
  for (const std::string& o : overrides_) next.parse_setting(o, errors);
  if (!errors.empty()) {
    for (const auto& e : errors) log_error("SIGHUP: " + printable(e));
    log_error("SIGHUP: config rejected, nothing changed");
    return;
  }
  // Startup-only keys must not change under a running daemon: refuse the whole file if one did.
  for (const ConfigKey& key : config_keys()) {
    if (key.live || key.name.ends_with(".*")) continue;
    if (next.text(key.name) != config_.text(key.name)) {
      log_error("SIGHUP: " + std::string(key.name) + " can only change with a restart; nothing changed");
      return;
    }
  }
  std::unique_ptr<algorithms::Algorithm> algorithm;
  const bool algorithm_changed =
      next.text("algorithm") != config_.text("algorithm") ||
      next.with_prefix("algorithm.args.") != config_.with_prefix("algorithm.args.");
  if (algorithm_changed) {
    algorithms::AlgorithmArgs args;
    for (auto& [k, v] : next.with_prefix("algorithm.args.")) args.emplace(k, v);
    if (Status s = algorithms::make_algorithm(next.text("algorithm"), args, algorithm); !s.ok()) {
      log_error("SIGHUP: algorithm: " + s.message() + "; nothing changed");
      return;
    }
  }
  if (lockstep_ && next.real("loop.hz") != config_.real("loop.hz")) {
    log_error("SIGHUP: loop.hz cannot change in lockstep (the fleet shares one rate); nothing changed");
    return;
  }
  // All checks passed: apply everything at once.
  (void)timer_.set_rate(next.real("loop.hz"));
  send_period_s_ = 1.0 / next.real("send.hz");
  snapshot_period_s_ = next.real("snapshot.interval_s");
  set_log_level(next.text("log.level"));
  if (shell_) shell_->set_allow_set(next.boolean("shell.allow_set"));
  if (algorithm) selector_->install(std::move(algorithm));
  config_ = std::move(next);
  publish_figures();
  log_info("SIGHUP: configuration reloaded");
}

std::string Daemon::owned_key_reason(std::string_view key) const {
  // What the loop writes itself, every tick or on every switch: a shell write would be overwritten at once.
  const std::string prefix = "agent." + agent_id_ + ".";
  if (!key.starts_with(prefix)) return {};
  const std::string_view rest = key.substr(prefix.size());
  for (std::string_view owned : {"location", "heading", "speed", "battery", "status", "time"}) {
    if (rest == owned)
      return "this daemon publishes it from the platform every tick; the shell may not write it";
  }
  if (rest == "algorithm.active" || rest == "algorithm.error") {
    return "this daemon writes it when it switches algorithm; set " + prefix +
           "algorithm (or use algorithm "
           "NAME) instead";
  }
  return {};
}

std::string Daemon::stats_text() const {
  const LoopStats s = timer_.stats();
  LoopFigures f;
  {
    std::lock_guard<std::mutex> guard(figures_mutex_);
    f = figures_;
  }
  std::ostringstream o;
  o << "agent.id=\"" << agent_id_ << "\"\n"
    << "version=" << kVersion << "\n"
    << "loop.hz=" << f.hz << "\n"
    << "loop.ticks=" << s.ticks << "\n"
    << "loop.overruns=" << s.overruns << "\n"
    << "loop.skipped=" << s.skipped << "\n"
    << "loop.lateness_p50_us=" << s.lateness_p50_us << "\n"
    << "loop.lateness_p99_us=" << s.lateness_p99_us << "\n"
    << "loop.lateness_max_us=" << s.lateness_max_us << "\n"
    << "loop.time_s=" << f.time_s << "\n"
    << "loop.lockstep_incomplete=" << lockstep_incomplete_.load() << "\n"
    << "kb.keys=" << kb_->size() << "\n"
    << "kb.clock=" << kb_->clock() << "\n"
    << "failsafe.comm_engaged=" << (f.comm_engaged ? 1 : 0) << "\n"
    << "failsafe.comm_trips=" << f.comm_trips << "\n";
  if (transport_) {
    const kb::TransportCounters c = transport_->counters();
    for (const kb::TransportCounterField& counter : kb::kTransportCounterFields)
      o << "transport." << counter.name << "=" << c.*counter.field << "\n";
    o << "transport.kernel_drops=" << transport_->kernel_drops() << "\n";
  }
  return o.str();
}

int Daemon::run() {
  if (transport_) {
    if (Status s = transport_->start(); !s.ok()) {
      log_error("transport: " + s.message());
      return 1;
    }
  }
  if (shell_) {
    if (Status s = shell_->start(); !s.ok()) {
      log_error("shell: " + s.message());
      return 1;
    }
    log_info("shell on " + config_.text("shell.bind") + ":" + std::to_string(shell_->bound_port()));
  }
  const double watchdog_period_s = static_cast<double>(notifier_.watchdog_usec()) * 1e-6 / 2;
  int64_t epoch = config_.integer("loop.epoch_mono_ns");
  if (const int64_t fd = config_.integer("loop.epoch_fd"); fd >= 0) {
    notifier_.notify("X_FLOTILLA_INITIALIZED=1");
    if (Status s = read_epoch(static_cast<int>(fd), flags_.stop, epoch); !s.ok()) {
      if (flags_.stop.load()) return 0;  // told to stop before the start
      log_error("loop.epoch_fd: " + s.message());
      return 1;
    }
  }
  if (lockstep_) timer_.lock_step(&*lockstep_);
  timer_.start(epoch);
  bool ready = false;
  while (!flags_.stop.load()) {
    if (!timer_.wait()) continue;  // interrupted by a signal: look at the flags
    if (flags_.reload.exchange(false)) reload();
    if (stall_at_tick_ > 0 && timer_.stats().ticks >= stall_at_tick_) {
      // Test hook: a stuck loop. Other threads (shell, transport) keep running; watchdog pings stop.
      while (!flags_.stop.load()) ::usleep(20000);
      break;
    }
    tick();
    const double wall = wall_s();
    if (!ready) {
      notifier_.notify("READY=1");
      ready = true;
    }
    // Petted from the loop thread only, so a stuck loop trips systemd's watchdog.
    if (watchdog_period_s > 0 && wall >= next_watchdog_s_) {
      notifier_.notify("WATCHDOG=1");
      next_watchdog_s_ = wall + watchdog_period_s;
    }
    if (notifier_.enabled() && wall >= next_status_s_) {
      const LoopStats s = timer_.stats();
      std::ostringstream o;
      o << "STATUS=tick " << s.ticks << ", overruns " << s.overruns << ", lateness p99 " << s.lateness_p99_us
        << " us";
      notifier_.notify(o.str());
      next_status_s_ = wall + 5;
    }
  }
  notifier_.notify("STOPPING=1");
  platform_->stop();
  if (transport_) {
    send_knowledge(timer_.now_s());  // last words: the final state
    if (lockstep_) lockstep_->finish_sending(transport_->last_sequence_sent());
    transport_->stop();
  }
  if (shell_) shell_->stop();
  save_snapshot_now();
  if (recorder_) recorder_->flush();
  log_info("stopped after " + std::to_string(timer_.stats().ticks) + " ticks");
  return 0;
}

}  // namespace flotilla::daemon
