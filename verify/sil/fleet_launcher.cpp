#include "verify/sil/fleet_launcher.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <mutex>
#include <thread>

#include "daemon/config.h"
#include "daemon/config_table.h"
#include "daemon/flotctl_client.h"
#include "daemon/lockstep_gate.h"
#include "daemon/startup_check.h"
#include "kb/unique_fd.h"
#include "verify/sil/fleet_monitor.h"
#include "verify/sil/mission_scoring.h"
#include "verify/sil/truth_digest.h"

namespace flotilla::verify {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

int64_t mono_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return int64_t{t.tv_sec} * 1'000'000'000 + t.tv_nsec;
}

// Binds `count` probe sockets to 127.0.0.1:0 at once (so the kernel
// hands out distinct free ports) and releases them for the daemons. Campaigns run missions in parallel
// threads: a port released here could be handed to another mission of this process before its daemon binds,
// so ports handed out recently are never reused, and a probe that lands on one is closed at once rather than
// held (holding it would make that mission's daemon fail to bind). Everything in this process that binds
// port 0 for a mission goes through here.
Status allocate_ports(size_t count, std::vector<uint16_t>& ports) {
  static std::mutex mutex;
  static std::deque<uint16_t> recent;  // the last kRecent ports handed out by this process
  constexpr size_t kRecent = 8192;
  std::lock_guard<std::mutex> guard(mutex);
  auto remember = [&](uint16_t port) {
    recent.push_back(port);
    if (recent.size() > kRecent) recent.pop_front();
  };
  auto is_recent = [&](uint16_t port) {
    return std::find(recent.begin(), recent.end(), port) != recent.end();
  };
  std::vector<UniqueFd> held;
  for (int attempts = 0; ports.size() < count; ++attempts) {
    if (attempts > 100000) return Status::error("cannot allocate distinct loopback UDP ports");
    UniqueFd fd(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof(a);
    if (!fd || ::bind(fd.get(), reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0 ||
        ::getsockname(fd.get(), reinterpret_cast<sockaddr*>(&a), &len) != 0) {
      return Status::error(std::string("cannot allocate a loopback UDP port: ") + std::strerror(errno));
    }
    const uint16_t port = ntohs(a.sin_port);
    if (is_recent(port)) continue;  // closed now: another mission's daemon is about to bind it
    held.push_back(std::move(fd));  // held until all are chosen, so the kernel does not repeat itself
    ports.push_back(port);
    remember(port);
  }
  return Status();
}

// The fleet domain of one mission: the scenario's, cut to leave room, plus a suffix unique on this machine
// (process id and a mission count, fixed width). Missions that run at once (parallel trials, campaigns or
// Slurm tasks on one node) then ignore each other's gossip as foreign even if a port is reused while a
// datagram is on its way.
std::string mission_domain(const std::string& scenario_domain) {
  static std::atomic<uint32_t> missions{0};
  const uint64_t tag = (static_cast<uint64_t>(::getpid()) << 24) | (missions.fetch_add(1) & 0xffffffu);
  char suffix[16];
  std::snprintf(suffix, sizeof(suffix), "-%012llx", static_cast<unsigned long long>(tag & 0xffffffffffffull));
  return scenario_domain.substr(0, kb::kMaxDomainBytes - std::strlen(suffix)) + suffix;
}

// An abstract-namespace datagram socket a child reports READY=1 to.
struct NotifyEndpoint {
  UniqueFd fd;
  std::string name;  // "@..." for NOTIFY_SOCKET
};

Status make_notify_endpoint(const std::string& name, NotifyEndpoint& out) {
  UniqueFd fd(::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0));
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::memcpy(a.sun_path + 1, name.data(), std::min(name.size(), sizeof(a.sun_path) - 2));
  const socklen_t len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + 1 + name.size());
  if (!fd || ::bind(fd.get(), reinterpret_cast<sockaddr*>(&a), len) != 0) {
    return Status::error("notify socket @" + name + ": " + std::strerror(errno));
  }
  out = NotifyEndpoint{std::move(fd), "@" + name};
  return Status();
}

struct Child {
  std::string id, role, dir;
  uint16_t gossip_port = 0, shell_port = 0;
  pid_t pid = -1;
  bool initialized = false, ready = false, exited = false;
  int exit_code = -1;
  NotifyEndpoint notify;
  UniqueFd epoch_read,
      epoch_write;       // the start handshake's socket pair (loop.epoch_fd = kEpochFd in the child)
  UniqueFd truth_write;  // the write end of the truth pipe (sil.truth_fd = kTruthFd in the child)
};

// Waits up to 50 ms for sd_notify messages from the children; sets `flag` on each child whose message holds
// `marker` for the first time and returns how many did.
size_t await_notify(std::vector<Child>& children, std::string_view marker, bool Child::*flag) {
  std::vector<pollfd> fds;
  for (Child& c : children) fds.push_back(pollfd{c.notify.fd.get(), POLLIN, 0});
  ::poll(fds.data(), fds.size(), 50);
  size_t newly = 0;
  for (Child& c : children) {
    char buf[256];
    ssize_t n;
    while ((n = ::recv(c.notify.fd.get(), buf, sizeof(buf), 0)) > 0) {
      if (!(c.*flag) &&
          std::string_view(buf, static_cast<size_t>(n)).find(marker) != std::string_view::npos) {
        c.*flag = true;
        ++newly;
      }
    }
  }
  return newly;
}

// The child's fds for loop.epoch_fd, loop.lockstep_fd and sil.truth_fd. The gate's and the truth pipe's own
// fds are kept at or above kGateSourceMinFd so that placing the epoch at 3 can never overwrite them.
constexpr int kEpochFd = 3;
constexpr int kGateFd = 4;
constexpr int kTruthFd = 5;
constexpr int kGateSourceMinFd = 10;

extern "C" char** environ;

pid_t spawn(const std::string& flotillad, const Child& c, int gate_fd) {
  // Everything the child needs is prepared before fork: campaigns launch from several threads, and after fork
  // only async-signal-safe calls are allowed.
  const std::string conf = c.dir + "/flotillad.conf";
  const std::string log = c.dir + "/flotillad.log";
  const std::string notify = "NOTIFY_SOCKET=" + c.notify.name;
  std::vector<char*> env;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::strncmp(*e, "NOTIFY_SOCKET=", 14) != 0) env.push_back(*e);
  }
  env.push_back(const_cast<char*>(notify.c_str()));
  env.push_back(nullptr);
  const char* argv[] = {flotillad.c_str(), "--config", conf.c_str(), nullptr};
  const pid_t parent = ::getpid();
  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  pid_t pid = ::fork();
  if (pid != 0) {
    if (log_fd >= 0) ::close(log_fd);
    return pid;
  }
  // Child: die with the launcher, whatever kills it (SIGKILL included).
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(1);
  ::setpgid(0, 0);  // a Ctrl-C in the terminal goes to the launcher, which stops children in order
  if (log_fd >= 0) {
    ::dup2(log_fd, 1);
    ::dup2(log_fd, 2);
  }
  if (c.epoch_read.get() == kEpochFd) {
    ::fcntl(kEpochFd, F_SETFD, 0);  // already in place: just keep it across exec
  } else if (::dup2(c.epoch_read.get(), kEpochFd) != kEpochFd) {
    ::_exit(126);
  }
  if (gate_fd >= 0 && ::dup2(gate_fd, kGateFd) != kGateFd) ::_exit(126);
  if (::dup2(c.truth_write.get(), kTruthFd) != kTruthFd) ::_exit(126);
  ::execve(argv[0], const_cast<char* const*>(argv), env.data());
  ::_exit(127);
}

void reap(Child& c, bool block) {
  if (c.exited || c.pid <= 0) return;
  int status = 0;
  if (::waitpid(c.pid, &status, block ? 0 : WNOHANG) == c.pid) {
    c.exited = true;
    c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
}

std::string stat_value(const std::string& stats, const std::string& key) {
  size_t at = stats.find(key + "=");
  if (at == std::string::npos) return "0";
  size_t end = stats.find('\n', at);
  return stats.substr(at + key.size() + 1, end - at - key.size() - 1);
}

std::string log_tail(const std::string& path) {
  std::ifstream in(path);
  std::string line, tail;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  for (size_t i = lines.size() > 5 ? lines.size() - 5 : 0; i < lines.size(); ++i) tail += "\n    " + lines[i];
  return tail;
}

}  // namespace

namespace {

// Start-up of one fleet: ports, monitor, configs, processes, then every daemon initialised and waiting for
// its epoch (loop.epoch_fd).
enum class Launch { kWaiting, kRetry, kFailed };

// Lockstep needs one loop.hz for the whole fleet (the gate counts ticks). The gate opens up to the mission
// plus kLockstepMarginS (every vehicle's clock is seen past the end, and the fleet stops there while the
// launcher collects its figures), and never more than kLockstepLeadS ahead of the slowest clock the monitor
// has seen: a launcher starved of CPU then holds the fleet back (its truth pipes never fill up).
constexpr double kLockstepMarginS = 2.0;
constexpr double kLockstepLeadS = 20.0;

Status lockstep_rate(const std::vector<ResolvedVehicle>& vehicles, double& hz) {
  const std::string fallback(daemon::find_config_key("loop.hz")->default_value);
  std::string first;
  for (const ResolvedVehicle& v : vehicles) {
    auto it = v.settings.find("loop.hz");
    const std::string mine = it == v.settings.end() ? fallback : it->second;
    if (!first.empty() && std::stod(mine) != std::stod(first)) {
      return Status::error("mission.lockstep: every vehicle needs the same loop.hz (" + vehicles[0].id +
                           " has " + first + ", " + v.id + " has " + mine + ")");
    }
    if (first.empty()) first = mine;
  }
  hz = std::stod(first.empty() ? fallback : first);
  return Status();
}

// The fleet's tick gate as the launcher holds it.
struct Lockstep {
  UniqueFd fd;  // loop.lockstep_fd in every child
  daemon::LockstepGate gate;
  double hz = 0;
  uint64_t last_tick = 0;  // the mission's end plus the margin

  // Lets the fleet run up to kLockstepLeadS past `seen_s`, the slowest vehicle clock the monitor has seen.
  void lead(double seen_s) {
    const auto ticks = static_cast<uint64_t>(std::ceil((std::max(0.0, seen_s) + kLockstepLeadS) * hz)) + 1;
    gate.set_tick_limit(std::min(ticks, last_tick));
  }
  // Every daemon has run exactly last_tick ticks and waits at the gate: stopping now cuts every recording at
  // the same tick.
  bool at_end() const { return gate.ticks_opened() >= last_tick && gate.parked(); }
};

struct Fleet {
  std::unique_ptr<FleetMonitor> monitor;
  std::vector<Child> children;
  std::unique_ptr<Lockstep> lockstep;  // mission.lockstep
};

// Most launches of one mission when a daemon loses its port to another process between allocation and
// bind (the ports are released by allocate_ports for the daemons to bind: a small window remains).
constexpr int kMaxLaunchAttempts = 3;
// Wall time from the epoch's announcement to tick 0: long enough for every daemon to wake from its read and
// sleep until the epoch, even on a loaded machine (a daemon that wakes later joins at the next tick).
constexpr int64_t kEpochLeadNs = 50'000'000;

void stop_children(std::vector<Child>& children) {
  for (Child& c : children) {
    if (c.pid > 0 && !c.exited) ::kill(c.pid, SIGKILL);
  }
  for (Child& c : children) reap(c, true);
}

Status launch(const Scenario& scenario, const std::vector<ResolvedVehicle>& vehicles,
              const LaunchOptions& options, Fleet& fleet, Launch& state, std::string& error) {
  state = Launch::kFailed;
  fleet = Fleet{};
  std::vector<uint16_t> ports;
  const std::string domain = mission_domain(scenario.domain);
  if (Status s = allocate_ports(vehicles.size() * 2, ports); !s.ok()) return s;
  fleet.monitor = std::make_unique<FleetMonitor>();
  std::vector<Child>& children = fleet.children;
  children.resize(vehicles.size());
  for (size_t i = 0; i < vehicles.size(); ++i) {
    Child& c = children[i];
    c.id = vehicles[i].id;
    c.role = vehicles[i].role;
    c.dir = options.out_dir + "/" + c.id;
    c.gossip_port = ports[2 * i];
    c.shell_port = ports[2 * i + 1];
    if (::mkdir(c.dir.c_str(), 0755) != 0 && errno != EEXIST) return Status::error("cannot create " + c.dir);
    std::string name =
        "flotilla-sil-" + std::to_string(::getpid()) + "-" + std::to_string(mono_ns()) + "-" + c.id;
    if (Status s = make_notify_endpoint(name, c.notify); !s.ok()) return s;
    // A socket pair rather than a pipe: send(MSG_NOSIGNAL) to a daemon that died raises no SIGPIPE.
    int pair[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair) != 0)
      return Status::error(std::string("socketpair: ") + std::strerror(errno));
    c.epoch_read.reset(pair[0]);
    c.epoch_write.reset(pair[1]);
    // Ground truth goes to the monitor on a pipe of its own, not through the knowledge base.
    int truth[2];
    if (::pipe2(truth, O_CLOEXEC) != 0) return Status::error(std::string("pipe2: ") + std::strerror(errno));
    UniqueFd truth_read(truth[0]), truth_write(truth[1]);
    c.truth_write.reset(::fcntl(truth_write.get(), F_DUPFD_CLOEXEC, kGateSourceMinFd));
    if (!c.truth_write) return Status::error(std::string("truth pipe: fcntl: ") + std::strerror(errno));
    if (Status s = fleet.monitor->add_truth_pipe(c.id, std::move(truth_read)); !s.ok()) return s;
  }
  for (size_t i = 0; i < vehicles.size(); ++i) {
    Child& c = children[i];
    std::string peers;
    for (const Child& o : children) {
      if (&o != &c) peers += (peers.empty() ? "" : ",") + ("127.0.0.1:" + std::to_string(o.gossip_port));
    }
    std::map<std::string, std::string> conf = vehicles[i].settings;
    conf.try_emplace("hal", "sim");
    // Apply gossip once per tick on the loop thread: the algorithm reads knowledge only at ticks, and a fleet
    // at a high time scale would otherwise wake each receive thread thousands of times per second. Lockstep
    // delivery (what tick N sent is applied at tick N+1) needs it.
    if (scenario.lockstep) {
      conf["transport.receive"] = "loop";
    } else {
      conf.try_emplace("transport.receive", "loop");
    }
    conf["agent.id"] = c.id;
    conf["fleet.domain"] = domain;
    if (scenario.multicast) {
      // One group and port per mission, from the first vehicle's port (never handed out twice at once);
      // bound to the group address, so nothing but the group's datagrams reaches the daemons.
      const uint16_t port = children[0].gossip_port;
      const std::string group = "239.255." + std::to_string(port >> 8) + "." + std::to_string(port & 255);
      conf["transport.mode"] = "multicast";
      conf["transport.bind"] = group;
      conf["transport.port"] = std::to_string(port);
      conf["transport.group"] = group + ":" + std::to_string(port);
      conf["transport.interface"] = "127.0.0.1";
    } else {
      conf["transport.mode"] = "unicast";
      conf["transport.bind"] = "127.0.0.1";
      conf["transport.port"] = std::to_string(c.gossip_port);
      conf["transport.peers"] = peers;
    }
    conf["shell.bind"] = "127.0.0.1";
    conf["shell.port"] = std::to_string(c.shell_port);
    conf["sim.time_scale"] = std::to_string(scenario.time_scale);
    conf["loop.epoch_fd"] = std::to_string(kEpochFd);  // tick 0 comes from the start handshake
    if (scenario.lockstep) conf["loop.lockstep_fd"] = std::to_string(kGateFd);
    conf["sil.truth_fd"] = std::to_string(kTruthFd);
    if (options.record) conf["record.dir"] = c.dir;
    std::ofstream f(c.dir + "/flotillad.conf");
    f << "# generated by flotilla sil from " << scenario.path << "\n";
    for (const auto& [k, v] : conf) f << k << " = " << v << "\n";
    if (!f) return Status::error("cannot write " + c.dir + "/flotillad.conf");
  }
  if (scenario.lockstep) {
    auto l = std::make_unique<Lockstep>();
    if (Status s = lockstep_rate(vehicles, l->hz); !s.ok()) return s;
    l->last_tick = static_cast<uint64_t>(std::ceil((scenario.duration_s + kLockstepMarginS) * l->hz)) + 1;
    UniqueFd made;
    if (Status s = daemon::LockstepGate::create(static_cast<uint32_t>(vehicles.size()), 0, made); !s.ok())
      return s;
    l->fd.reset(::fcntl(made.get(), F_DUPFD_CLOEXEC, kGateSourceMinFd));
    if (!l->fd) return Status::error(std::string("lockstep gate: fcntl: ") + std::strerror(errno));
    if (Status s = daemon::LockstepGate::attach(l->fd.get(), l->gate); !s.ok()) return s;
    l->lead(0);
    fleet.lockstep = std::move(l);
  }
  for (Child& c : children) {
    c.pid = spawn(options.flotillad, c, fleet.lockstep ? fleet.lockstep->fd.get() : -1);
    c.epoch_read.reset();   // the child has its copies
    c.truth_write.reset();  // and the monitor sees the pipe's end once the child has exited
  }

  // Wait until every daemon says it is initialised (sockets bound, platform and algorithm built).
  const auto t0 = Clock::now();
  for (size_t initialized = 0; initialized < children.size();) {
    initialized += await_notify(children, "X_FLOTILLA_INITIALIZED=1", &Child::initialized);
    fleet.monitor->receive();
    for (Child& c : children) {
      reap(c, false);
      if (!c.exited) continue;
      const std::string tail = log_tail(c.dir + "/flotillad.log");
      error = "vehicle " + c.id + " exited with code " + std::to_string(c.exit_code) + ":" + tail;
      state = !c.initialized && tail.find("Address already in use") != std::string::npos ? Launch::kRetry
                                                                                         : Launch::kFailed;
      return Status();
    }
    if (seconds_since(t0) > 15.0) {
      error = "vehicles not initialised within 15 s";
      return Status();
    }
    if (options.interrupt != nullptr && options.interrupt->load()) {
      error = "interrupted";
      return Status();
    }
  }
  state = Launch::kWaiting;
  return Status();
}

}  // namespace

std::vector<std::string> check_fleet_config(const Scenario& scenario,
                                            const std::vector<ResolvedVehicle>& vehicles) {
  std::vector<std::string> errors;
  for (const ResolvedVehicle& v : vehicles) {
    daemon::Config config;
    std::vector<std::string> mine;
    for (const auto& [key, value] : v.settings) {
      if (Status s = config.set(key, value); !s.ok()) mine.push_back(s.message());
    }
    if (!v.settings.contains("hal")) (void)config.set("hal", "sim");  // as launch() does
    if (mine.empty()) mine = daemon::check_startup_config(config);
    for (const std::string& m : mine) errors.push_back("vehicle " + v.id + ": " + m);
  }
  double hz = 0;
  if (scenario.lockstep) {
    if (Status s = lockstep_rate(vehicles, hz); !s.ok()) errors.push_back(s.message());
  }
  return errors;
}

Status run_mission(const Scenario& scenario, const std::vector<ResolvedVehicle>& vehicles,
                   const LaunchOptions& options, MissionResult& result) {
  result = MissionResult{};
  const auto t0 = Clock::now();
  if (::mkdir(options.out_dir.c_str(), 0755) != 0 && errno != EEXIST) {
    return Status::error("cannot create " + options.out_dir + ": " + std::strerror(errno));
  }
  Fleet fleet;
  Launch state = Launch::kRetry;
  for (int attempt = 1; state == Launch::kRetry; ++attempt) {
    std::string error;
    if (Status s = launch(scenario, vehicles, options, fleet, state, error); !s.ok()) {
      stop_children(fleet.children);
      return s;
    }
    if (state == Launch::kRetry && attempt == kMaxLaunchAttempts) {
      state = Launch::kFailed;
      error += " (after " + std::to_string(attempt) + " launches)";
    }
    if (state != Launch::kWaiting) {
      stop_children(fleet.children);
      result.error = error;
    }
  }
  std::unique_ptr<FleetMonitor>& monitor = fleet.monitor;
  std::vector<Child>& children = fleet.children;
  bool failed = state != Launch::kWaiting;

  // Tick 0 of every daemon at one CLOCK_MONOTONIC instant, so their virtual clocks agree.
  if (!failed) {
    const std::string epoch = std::to_string(mono_ns() + kEpochLeadNs) + "\n";
    for (Child& c : children) {
      (void)!::send(c.epoch_write.get(), epoch.data(), epoch.size(), MSG_NOSIGNAL);
      c.epoch_write.reset();
    }
  }

  // In lockstep a loaded machine slows the mission down instead of skipping ticks: allow for that.
  const double wall_limit = options.wall_timeout_s > 0
                                ? options.wall_timeout_s
                                : 3.0 * scenario.duration_s / scenario.time_scale + 20.0 +
                                      (scenario.lockstep ? 0.1 : 0.0) * scenario.duration_s;
  std::vector<std::string> ids;
  for (const Child& c : children) ids.push_back(c.id);
  auto interrupted = [&] { return options.interrupt != nullptr && options.interrupt->load(); };
  auto any_crashed = [&] {
    for (Child& c : children) {
      reap(c, false);
      if (c.exited) {
        result.error = "vehicle " + c.id + " exited with code " + std::to_string(c.exit_code) + ":" +
                       log_tail(c.dir + "/flotillad.log");
        return true;
      }
    }
    return false;
  };

  // Wait for READY=1 (first tick done) from every child.
  const auto ready_t0 = Clock::now();
  for (size_t ready = 0; ready < children.size() && !failed;) {
    ready += await_notify(children, "READY=1", &Child::ready);
    monitor->receive();
    if (any_crashed()) failed = true;
    if (seconds_since(ready_t0) > 15.0 && ready < children.size()) {
      result.error = "vehicles not ready within 15 s";
      failed = true;
    }
    if (interrupted() && !failed) {
      result.error = "interrupted";
      failed = true;
    }
  }

  // Run until every vehicle's clock has reached the mission length (in lockstep: until the whole fleet waits
  // at its last tick), reading the truth pipes every few milliseconds (each holds far more than arrives in
  // between).
  while (!failed) {
    monitor->receive();
    const double t = monitor->min_time_s(ids);
    result.sim_seconds = std::max(result.sim_seconds, t);
    if (fleet.lockstep) fleet.lockstep->lead(t);
    if (t >= scenario.duration_s && (!fleet.lockstep || fleet.lockstep->at_end())) break;
    if (any_crashed()) {
      failed = true;
    } else if (seconds_since(t0) > wall_limit) {
      result.error =
          "timeout: " + std::to_string(wall_limit) + " s wall, simulated time reached " + std::to_string(t);
      failed = true;
    } else if (interrupted()) {
      result.error = "interrupted";
      failed = true;
    }
    if (!failed) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }

  // Before stopping: does each vehicle's knowledge hold every other's location? And its loop figures.
  for (Child& c : children) {
    VehicleResult v{c.id, c.role};
    daemon::ShellClient client;
    std::string reply;
    if (!c.exited && daemon::ShellClient::connect("127.0.0.1", c.shell_port, client).ok()) {
      if (client.request("stats", 2000, reply).ok()) {
        v.ticks = std::stoull(stat_value(reply, "loop.ticks"));
        v.overruns = std::stoull(stat_value(reply, "loop.overruns"));
        v.lockstep_incomplete = std::stoull(stat_value(reply, "loop.lockstep_incomplete"));
      }
      v.knows_everyone = true;
      for (const Child& o : children) {
        if (&o == &c) continue;
        if (!client.request("get agent." + o.id + ".location", 2000, reply).ok() ||
            reply.starts_with("ERR")) {
          v.knows_everyone = false;
        }
      }
    }
    result.vehicles.push_back(v);
    monitor->receive();
  }
  // Stop cleanly, then make sure.
  for (Child& c : children) {
    if (!c.exited) ::kill(c.pid, SIGTERM);
  }
  const auto stop_t0 = Clock::now();
  for (bool all = false; !all && seconds_since(stop_t0) < 5.0;) {
    all = true;
    for (Child& c : children) {
      reap(c, false);
      all = all && c.exited;
    }
    monitor->receive();
    if (!all) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  for (size_t i = 0; i < children.size(); ++i) {
    Child& c = children[i];
    if (!c.exited) {
      ::kill(c.pid, SIGKILL);
      reap(c, true);
    }
    result.vehicles[i].exit_code = c.exit_code;
    result.vehicles[i].crashed = failed && c.exit_code != 0;
    result.ticks += result.vehicles[i].ticks;
    result.overruns += result.vehicles[i].overruns;
  }
  monitor->receive();  // the last words: truth pipes read to their end

  std::map<std::string, std::string> roles;
  for (const Child& c : children) roles[c.id] = c.role;
  const std::map<std::string, std::vector<TruthSample>> truth = monitor->truth();
  for (const Child& c : children) {
    auto it = truth.find(c.id);
    result.truth_samples[c.id] = it == truth.end() ? 0 : it->second.size();
  }
  result.outcome = score_mission(roles, truth, scenario.outcome, scenario.duration_s);
  result.digest = truth_digest(truth);
  result.wall_seconds = seconds_since(t0);
  result.ok = !failed;
  for (const VehicleResult& v : result.vehicles) {
    if (v.exit_code != 0) {
      result.ok = false;
      if (result.error.empty())
        result.error = "vehicle " + v.id + " exited with code " + std::to_string(v.exit_code);
    }
  }
  for (const VehicleResult& v : result.vehicles) {
    if (result.ok && v.lockstep_incomplete > 0) {
      result.ok = false;
      result.error =
          "vehicle " + v.id + ": " + std::to_string(v.lockstep_incomplete) +
          " ticks went on without all of the previous tick's gossip (lockstep delivery timed out): "
          "not reproducible";
    }
  }
  if (result.ok && result.sim_seconds < scenario.duration_s) {
    result.ok = false;
    result.error = "mission cut short at " + std::to_string(result.sim_seconds) + " of " +
                   std::to_string(scenario.duration_s) + " simulated s";
  }
  // A mission that did not run to its end (a vehicle killed, a timeout, Ctrl-C, lost samples) is an error,
  // never a success or a failure: the score of its first part says nothing about the whole mission.
  if (!result.ok) result.outcome.reset();
  return Status();
}

}  // namespace flotilla::verify
