// End-to-end: real flotillad processes (null HAL) talking gossip and the UDP shell on loopback.
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <thread>

#include "kb/gossip_wire.h"
#include "kb/transport_counters.h"
#include "process.h"
#include "tests/support/test_files.h"

namespace flotilla::testing {
namespace {

struct Node {
  std::string id;
  uint16_t gossip_port = 0, shell_port = 0;
};

std::vector<std::string> daemon_args(const Node& self, const std::vector<Node>& peers,
                                     const std::string& extra_conf = "") {
  std::string peer_list;
  for (const Node& p : peers)
    peer_list += (peer_list.empty() ? "" : ",") + std::string("127.0.0.1:") + std::to_string(p.gossip_port);
  std::vector<std::string> a = {FLOTILLAD_PATH,
                                "--set",
                                "agent.id=" + self.id,
                                "--set",
                                "transport.port=" + std::to_string(self.gossip_port),
                                "--set",
                                "transport.peers=" + peer_list,
                                "--set",
                                "transport.resync_s=1",
                                "--set",
                                "shell.port=" + std::to_string(self.shell_port),
                                "--set",
                                "shell.allow_set=true",
                                "--set",
                                "loop.hz=50",
                                "--set",
                                "send.hz=20"};
  if (!extra_conf.empty()) {
    a.push_back("--config");
    a.push_back(extra_conf);
  }
  return a;
}

// Polls `get KEY` on `port` until the reply equals `expected` or `timeout_ms` passes; returns the last reply.
std::string wait_for(uint16_t port, const std::string& key, const std::string& expected,
                     int timeout_ms = 8000) {
  std::string last;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (std::chrono::steady_clock::now() < until) {
    if (auto r = udp_request(port, "get " + key, 300)) {
      last = *r;
      while (!last.empty() && last.back() == '\n') last.pop_back();
      if (last == key + "=" + expected) return last;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return last;
}

bool wait_ready(uint16_t shell_port) {
  for (int i = 0; i < 100; ++i) {
    if (udp_request(shell_port, "stats", 100)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

class TwoDaemons : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = make_temp_dir("e2e");
    a_ = {"boat1", free_udp_port(), free_udp_port()};
    b_ = {"boat2", free_udp_port(), free_udp_port()};
    pa_ = std::make_unique<Process>(daemon_args(a_, {b_}), dir_ + "/boat1.log");
    pb_ = std::make_unique<Process>(daemon_args(b_, {a_}), dir_ + "/boat2.log");
    ASSERT_TRUE(wait_ready(a_.shell_port)) << pa_->log();
    ASSERT_TRUE(wait_ready(b_.shell_port)) << pb_->log();
  }
  std::string dir_;
  Node a_, b_;
  std::unique_ptr<Process> pa_, pb_;
};

// Tests that a key set through one daemon's shell can be read from the other's (gossip between processes).
TEST_F(TwoDaemons, SetOnOneGetFromTheOther) {
  auto r = udp_request(a_.shell_port, "set swarm.mission \"survey\"");
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->rfind("ERR", 0), std::string::npos) << *r;
  EXPECT_EQ(wait_for(b_.shell_port, "swarm.mission", "\"survey\""), "swarm.mission=\"survey\"");
  // And each knows where the other is (published every tick by the monitor step).
  EXPECT_EQ(wait_for(b_.shell_port, "agent.boat1.location", "[0.0,0.0,0.0]"),
            "agent.boat1.location=[0.0,0.0,0.0]");
}

// Tests that `del` on one daemon deletes the key on the other (issue 15, defect 13), that a key the daemon
// owns is refused, and that the peer may then set the key with another type, which reaches the first.
TEST_F(TwoDaemons, DelReachesThePeerAndSetRevivesWithAnotherType) {
  ASSERT_EQ(udp_request(a_.shell_port, "set swarm.mistyped \"2.5\"").value_or(""),
            "swarm.mistyped=\"2.5\"\n");
  ASSERT_EQ(wait_for(b_.shell_port, "swarm.mistyped", "\"2.5\""), "swarm.mistyped=\"2.5\"");
  EXPECT_TRUE(udp_request(a_.shell_port, "del agent.boat1.speed")
                  .value_or("")
                  .starts_with("ERR key \"agent.boat1.speed\": this daemon "));
  EXPECT_EQ(udp_request(a_.shell_port, "del swarm.mistyped").value_or(""), "swarm.mistyped=<deleted>\n");
  std::string reply;
  for (int i = 0; i < 160 && reply != "ERR no such key: swarm.mistyped\n"; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    reply = udp_request(b_.shell_port, "get swarm.mistyped", 300).value_or("");
  }
  EXPECT_EQ(reply, "ERR no such key: swarm.mistyped\n");
  EXPECT_EQ(udp_request(b_.shell_port, "set swarm.mistyped 2.5").value_or(""), "swarm.mistyped=2.5\n");
  EXPECT_EQ(wait_for(a_.shell_port, "swarm.mistyped", "2.5"), "swarm.mistyped=2.5");
}

// Tests that swarm.algorithm switches every agent, and a bad name is refused while the old algorithm keeps
// running.
TEST_F(TwoDaemons, SwitchesAlgorithmThroughSwarmKey) {
  ASSERT_TRUE(udp_request(a_.shell_port, "set swarm.algorithm.args.tolerance \"2\"").has_value());
  ASSERT_TRUE(udp_request(a_.shell_port, "set swarm.algorithm \"hold\"").has_value());
  EXPECT_EQ(wait_for(b_.shell_port, "agent.boat2.algorithm.active", "\"hold\""),
            "agent.boat2.algorithm.active=\"hold\"");
  EXPECT_EQ(wait_for(a_.shell_port, "agent.boat1.algorithm.active", "\"hold\""),
            "agent.boat1.algorithm.active=\"hold\"");
  ASSERT_TRUE(udp_request(a_.shell_port, "set swarm.algorithm \"teleport\"").has_value());
  std::string err;
  for (int i = 0; i < 160 && err.find("teleport") == std::string::npos; ++i) {
    err = udp_request(b_.shell_port, "get agent.boat2.algorithm.error", 300).value_or("");
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_NE(err.find("unknown algorithm \\\"teleport\\\""), std::string::npos) << err;
  EXPECT_EQ(wait_for(b_.shell_port, "agent.boat2.algorithm.active", "\"hold\"", 500),
            "agent.boat2.algorithm.active=\"hold\"");
}

// Tests that `algorithm` replies once the switch has taken effect: right after the reply, the new algorithm
// runs, also when the previous switch left arguments behind (it used to reply success while they made the
// loop refuse the switch and the old algorithm kept running).
TEST(DaemonShell, AlgorithmRepliesOnceSwitched) {
  const std::string dir = make_temp_dir("e2e");
  Node n{"boat12", free_udp_port(), free_udp_port()};
  Process p(daemon_args(n, {}), dir + "/log");
  ASSERT_TRUE(wait_ready(n.shell_port)) << p.log();
  const std::string active = "get agent.boat12.algorithm.active";
  EXPECT_EQ(udp_request(n.shell_port, "algorithm hold position=1,1").value_or(""), "algorithm=\"hold\"\n");
  EXPECT_EQ(udp_request(n.shell_port, active).value_or(""), "agent.boat12.algorithm.active=\"hold\"\n");
  EXPECT_EQ(udp_request(n.shell_port, "algorithm null").value_or(""), "algorithm=\"null\"\n");
  EXPECT_EQ(udp_request(n.shell_port, active).value_or(""), "agent.boat12.algorithm.active=\"null\"\n")
      << udp_request(n.shell_port, "get agent.boat12.algorithm.error").value_or("");
}

// Tests that flooding the shell does not make the loop overrun (10 Hz, the default rate: an overrun means a
// tick delayed past the next deadline, 100 ms).
TEST(DaemonShell, FloodLeavesLoopAlone) {
  const std::string dir = make_temp_dir("e2e");
  Node n{"boat6", free_udp_port(), free_udp_port()};
  auto args = daemon_args(n, {});
  auto at = std::find(args.begin(), args.end(), "loop.hz=50");
  ASSERT_NE(at, args.end());
  *at = "loop.hz=10";
  Process p(args, dir + "/log");
  ASSERT_TRUE(wait_ready(n.shell_port)) << p.log();
  for (int i = 0; i < 5000; ++i) (void)udp_request(n.shell_port, "get agent.boat6.location", 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  auto stats = udp_request(n.shell_port, "stats", 2000);
  ASSERT_TRUE(stats.has_value());
  EXPECT_NE(stats->find("loop.overruns=0\n"), std::string::npos) << *stats;
  EXPECT_EQ(stats->find("shell.requests=0\n"), std::string::npos) << "the flood never reached the shell";
}

// Tests that a bad configuration exits 2 with a message naming file, line and key, before anything starts.
TEST(DaemonConfig, BadConfigExitsTwo) {
  const std::string dir = make_temp_dir("e2e");
  const std::string conf = dir + "/bad.conf";
  std::ofstream(conf) << "agent.id = boat1\nloop.hz = 0\n";
  Process p({FLOTILLAD_PATH, "--config", conf}, dir + "/log");
  EXPECT_EQ(p.wait(5000), 2);
  EXPECT_NE(p.log().find(conf + ":2: loop.hz: \"0\" must be between 0.1 and 1000 inclusive"),
            std::string::npos)
      << p.log();
  Process check({FLOTILLAD_PATH, "--check-config", conf}, dir + "/log2");
  EXPECT_EQ(check.wait(5000), 2);
}

// Tests that a bad --set names its source as "--set" (not a line of a file that does not exist), whatever it
// holds: a second line in it is part of its value, not another setting.
TEST(DaemonConfig, SetErrorsNameTheOption) {
  const std::string dir = make_temp_dir("e2e");
  const std::string conf = dir + "/d.conf";
  std::ofstream(conf) << "loop.hz = 20\n";
  Process p(
      {FLOTILLAD_PATH, "--check-config", conf, "--set", "send.hz=0", "--set", "log.level=info\nloop.hz=0"},
      dir + "/log");
  EXPECT_EQ(p.wait(5000), 2);
  EXPECT_NE(p.log().find("flotillad: --set: send.hz: \"0\" must be between 0.1 and 1000 inclusive"),
            std::string::npos)
      << p.log();
  EXPECT_NE(p.log().find("flotillad: --set: log.level: \"info\\x0aloop.hz=0\" must be one of"),
            std::string::npos)
      << p.log();
  EXPECT_EQ(p.log().find("--set:1"), std::string::npos) << p.log();
  EXPECT_EQ(p.log().find("--set:2"), std::string::npos) << p.log();
}

// Tests that --check-config also builds the start algorithm and the hal, as a start would: each bad one is a
// line naming it and exit code 2.
TEST(DaemonConfig, CheckConfigBuildsAlgorithmAndHal) {
  const std::string dir = make_temp_dir("e2e");
  const std::string conf = dir + "/d.conf";
  std::ofstream(conf) << "algorithm = teleport\nhal = platypus\n";
  Process p({FLOTILLAD_PATH, "--check-config", conf}, dir + "/log");
  EXPECT_EQ(p.wait(5000), 2);
  EXPECT_NE(p.log().find("flotillad: " + conf + ":1: algorithm: unknown algorithm \"teleport\""),
            std::string::npos)
      << p.log();
  EXPECT_NE(p.log().find("flotillad: " + conf + ":2: hal=platypus: frame.origin must be set"),
            std::string::npos)
      << p.log();
  EXPECT_EQ(p.log().find(": ok"), std::string::npos) << p.log();
}

// Tests that the longest agent id the check accepts runs (every derived key fits), and one byte more is a
// configuration error for --check-config and for a start alike (a 233-byte id used to pass --check-config
// and then abort the daemon).
TEST(DaemonConfig, AgentIdMustLeaveRoomForItsKeys) {
  const std::string dir = make_temp_dir("e2e");
  Node n{std::string(64, 'x'), free_udp_port(), free_udp_port()};
  Process ok(daemon_args(n, {}), dir + "/ok.log");
  ASSERT_TRUE(wait_ready(n.shell_port)) << ok.log();
  EXPECT_EQ(wait_for(n.shell_port, "agent." + n.id + ".algorithm.active", "\"null\""),
            "agent." + n.id + ".algorithm.active=\"null\"");
  ok.signal(SIGTERM);
  EXPECT_EQ(ok.wait(5000), 0) << ok.log();
  for (const size_t length : {65, 233}) {
    Process check(
        {FLOTILLAD_PATH, "--check-config", "/dev/null", "--set", "agent.id=" + std::string(length, 'x')},
        dir + "/check.log");
    EXPECT_EQ(check.wait(5000), 2) << check.log();
    EXPECT_NE(check.log().find("agent.id: "), std::string::npos) << check.log();
    Process start({FLOTILLAD_PATH, "--set", "transport.mode=none", "--set", "shell.enabled=false", "--set",
                   "agent.id=" + std::string(length, 'x')},
                  dir + "/start.log");
    EXPECT_EQ(start.wait(5000), 2) << start.log();
  }
}

// Tests that a folder given as --config or --check-config is a configuration error, not an empty file.
TEST(DaemonConfig, FolderAsConfigExitsTwo) {
  const std::string dir = make_temp_dir("e2e");
  Process check({FLOTILLAD_PATH, "--check-config", dir}, dir + "/check.log");
  EXPECT_EQ(check.wait(5000), 2) << check.log();
  EXPECT_NE(check.log().find(dir + ": cannot read (Is a directory)"), std::string::npos) << check.log();
  EXPECT_EQ(check.log().find(": ok"), std::string::npos) << check.log();
  Process start(
      {FLOTILLAD_PATH, "--config", dir, "--set", "transport.mode=none", "--set", "shell.enabled=false"},
      dir + "/start.log");
  EXPECT_EQ(start.wait(5000), 2) << start.log();
}

// Tests that an unusable state.dir is a configuration error (exit 2, for --check-config too) before anything
// starts: a regular file, a folder nobody may write in (sysfs), one that cannot be created, and a FIFO where
// the snapshot goes (which used to block the start in open()).
TEST(DaemonConfig, UnusableStateDirExitsTwo) {
  const std::string dir = make_temp_dir("e2e");
  std::ofstream(dir + "/file") << "x\n";
  ASSERT_EQ(::mkdir((dir + "/fifo").c_str(), 0700), 0);
  ASSERT_EQ(::mkfifo((dir + "/fifo/kb.snapshot").c_str(), 0600), 0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {dir + "/file", " is not a folder"},
      {"/sys/kernel", "cannot write in /sys/kernel"},
      {"/sys/kernel/flotilla", "cannot create /sys/kernel/flotilla"},
      {dir + "/fifo", dir + "/fifo/kb.snapshot is not a regular file"},
  };
  for (const auto& [state_dir, why] : cases) {
    SCOPED_TRACE(state_dir);
    Process check({FLOTILLAD_PATH, "--check-config", "/dev/null", "--set", "state.dir=" + state_dir},
                  dir + "/check.log");
    EXPECT_EQ(check.wait(5000), 2) << check.log();
    EXPECT_NE(check.log().find("state.dir: "), std::string::npos) << check.log();
    EXPECT_NE(check.log().find(why), std::string::npos) << check.log();
    Process start({FLOTILLAD_PATH, "--set", "shell.enabled=false", "--set", "transport.port=0", "--set",
                   "state.dir=" + state_dir},
                  dir + "/start.log");
    EXPECT_EQ(start.wait(5000), 2) << start.log();
  }
  struct stat st {};
  EXPECT_NE(::stat("/sys/kernel/flotilla", &st), 0) << "the check must leave nothing behind";
}

// Tests that settings only the transport or the shell can judge (a peer that is not host:port, a group that
// is not multicast, a missing key file, a shell address that is a name) are configuration errors too: a
// start exits 2 before anything starts, one line each naming file, line and key.
TEST(DaemonConfig, TransportAndShellSettingsAreCheckedBeforeStart) {
  const std::string dir = make_temp_dir("e2e");
  const std::string conf = dir + "/d.conf";
  std::ofstream(conf) << "hal = null\ntransport.peers = foo\nshell.bind = localhost\n"
                      << "transport.key_file = " << dir << "/missing.key\n";
  Process p({FLOTILLAD_PATH, "--config", conf}, dir + "/log");
  EXPECT_EQ(p.wait(5000), 2);
  EXPECT_NE(p.log().find(conf + ":2: transport.peers:"), std::string::npos) << p.log();
  EXPECT_NE(p.log().find(conf + ":3: shell.bind: \"localhost\" is not a numeric IPv4 address"),
            std::string::npos)
      << p.log();
  EXPECT_NE(p.log().find(conf + ":4: transport.key_file:"), std::string::npos) << p.log();
  EXPECT_EQ(p.log().find("shell on"), std::string::npos) << "nothing may start: " << p.log();

  std::ofstream(conf) << "transport.mode = multicast\ntransport.group = 127.0.0.1:7000\n";
  Process q({FLOTILLAD_PATH, "--check-config", conf}, dir + "/log2");
  EXPECT_EQ(q.wait(5000), 2);
  EXPECT_NE(q.log().find(conf + ":2: transport.group: 127.0.0.1 is not a multicast address"),
            std::string::npos)
      << q.log();
}

// Tests that loop.epoch_fd waits for tick 0's time on the fd: a line that is not a time exits 1 naming the
// key, and a valid (past) epoch starts the loop, which then stops cleanly on SIGTERM.
TEST(DaemonStartHandshake, EpochFdNeedsATimeAndThenRuns) {
  const std::string dir = make_temp_dir("e2e");
  std::ofstream(dir + "/soon") << "soon\n";
  std::ofstream(dir + "/past") << "1\n";
  // The epoch file is inherited as an open fd (no shell redirection: under qemu-user only our own programs
  // can be started, through the emulator).
  auto start = [&](const std::string& file, const std::string& log) {
    const int fd = ::open((dir + "/" + file).c_str(), O_RDONLY);  // no O_CLOEXEC: the daemon inherits it
    EXPECT_GE(fd, 0);
    auto p = std::make_unique<Process>(
        std::vector<std::string>{FLOTILLAD_PATH, "--set", "transport.mode=none", "--set",
                                 "shell.enabled=false", "--set", "loop.epoch_fd=" + std::to_string(fd)},
        dir + "/" + log);
    ::close(fd);
    return p;
  };
  auto bad = start("soon", "bad.log");
  EXPECT_EQ(bad->wait(5000), 1);
  EXPECT_NE(bad->log().find("loop.epoch_fd: \"soon\" is not a positive CLOCK_MONOTONIC time in ns"),
            std::string::npos)
      << bad->log();
  auto good = start("past", "good.log");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  good->signal(SIGTERM);
  EXPECT_EQ(good->wait(5000), 0) << good->log();
}

// Tests that SIGTERM stops cleanly with a snapshot, and the next start loads it.
TEST(DaemonLifecycle, SnapshotSurvivesRestart) {
  const std::string dir = make_temp_dir("e2e");
  Node n{"boat7", free_udp_port(), free_udp_port()};
  auto args = daemon_args(n, {});
  args.insert(args.end(), {"--set", "state.dir=" + dir + "/state"});
  {
    Process p(args, dir + "/run1.log");
    ASSERT_TRUE(wait_ready(n.shell_port)) << p.log();
    auto r = udp_request(n.shell_port, "set agent.boat7.note [1,2,3]");
    ASSERT_TRUE(r.has_value());
    p.signal(SIGTERM);
    EXPECT_EQ(p.wait(5000), 0) << p.log();
  }
  struct stat st {};
  ASSERT_EQ(::stat((dir + "/state/kb.snapshot").c_str(), &st), 0);
  Process p(args, dir + "/run2.log");
  ASSERT_TRUE(wait_ready(n.shell_port)) << p.log();
  EXPECT_EQ(wait_for(n.shell_port, "agent.boat7.note", "[1,2,3]", 2000), "agent.boat7.note=[1,2,3]");
  EXPECT_NE(p.log().find("records from"), std::string::npos) << p.log();
}

// Tests that a corrupted snapshot is kept aside (kb.snapshot.corrupt-<unix seconds>, named in the log) rather
// than overwritten by the next save: the records it may still hold and the evidence survive.
TEST(DaemonLifecycle, CorruptSnapshotIsKeptAside) {
  const std::string dir = make_temp_dir("e2e");
  const std::string state = dir + "/state";
  ASSERT_EQ(::mkdir(state.c_str(), 0700), 0);
  const std::string garbage = "FLKBSNP1 but then nothing that checks out";
  std::ofstream(state + "/kb.snapshot") << garbage;
  Node n{"boat11", free_udp_port(), free_udp_port()};
  auto args = daemon_args(n, {});
  args.insert(args.end(), {"--set", "state.dir=" + state});
  Process p(args, dir + "/log");
  ASSERT_TRUE(wait_ready(n.shell_port)) << p.log();
  p.signal(SIGTERM);
  ASSERT_EQ(p.wait(5000), 0) << p.log();
  const std::string log = p.log();
  const size_t at = log.find(state + "/kb.snapshot.corrupt-");
  ASSERT_NE(at, std::string::npos) << log;
  const std::string kept = log.substr(at, log.find_first_of(" \n)", at) - at);
  std::ifstream in(kept);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes, garbage) << kept;
  struct stat st {};
  EXPECT_EQ(::stat((state + "/kb.snapshot").c_str(), &st), 0) << "the stop saves a new snapshot";
}

// Tests that SIGHUP with a bad file changes nothing, and with a good file applies the live keys.
TEST(DaemonLifecycle, SighupRejectsBadFile) {
  const std::string dir = make_temp_dir("e2e");
  const std::string conf = dir + "/d.conf";
  Node n{"boat8", free_udp_port(), free_udp_port()};
  std::ofstream(conf) << "send.hz = 4\nloop.hz = 40\n";
  auto args = daemon_args(n, {}, conf);
  auto at = std::find(args.begin(), args.end(), "loop.hz=50");  // let the file own loop.hz (--set would win)
  ASSERT_NE(at, args.end());
  args.erase(at - 1, at + 1);
  Process p(args, dir + "/log");
  ASSERT_TRUE(wait_ready(n.shell_port)) << p.log();
  std::ofstream(conf, std::ios::trunc) << "send.hz = 4\nloop.hz = 0\n";  // bad line 2: nothing may change
  p.signal(SIGHUP);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  auto stats = udp_request(n.shell_port, "stats");
  ASSERT_TRUE(stats.has_value());
  EXPECT_NE(stats->find("loop.hz=40\n"), std::string::npos) << *stats;
  EXPECT_NE(p.log().find("config rejected, nothing changed"), std::string::npos) << p.log();

  std::ofstream(conf, std::ios::trunc) << "loop.hz = 25\n";
  p.signal(SIGHUP);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  stats = udp_request(n.shell_port, "stats");
  ASSERT_TRUE(stats.has_value());
  EXPECT_NE(stats->find("loop.hz=25\n"), std::string::npos) << *stats;
}

// Reads `key=N` from a stats reply (-1 if absent).
double stat_number(const std::string& stats, const std::string& key) {
  const size_t at = stats.find("\n" + key + "=");
  if (at == std::string::npos) return -1;
  return std::stod(stats.substr(at + key.size() + 2));
}

// Tests that a SIGHUP storm neither drops ticks nor freezes the loop: after 60 reloads in about 0.6 s the
// loop's virtual time still matches the ticks it ran (plus any deadlines it counted as skipped), and it keeps
// ticking.
TEST(DaemonLifecycle, SighupStormKeepsTicking) {
  const std::string dir = make_temp_dir("e2e");
  const std::string conf = dir + "/d.conf";
  Node n{"boat9", free_udp_port(), free_udp_port()};
  std::ofstream(conf) << "loop.hz = 20\n";
  auto args = daemon_args(n, {}, conf);
  auto at = std::find(args.begin(), args.end(), "loop.hz=50");  // let the file own loop.hz
  ASSERT_NE(at, args.end());
  args.erase(at - 1, at + 1);
  Process p(args, dir + "/log");
  ASSERT_TRUE(wait_ready(n.shell_port)) << p.log();
  for (int i = 0; i < 60; ++i) {
    p.signal(SIGHUP);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const std::string before = udp_request(n.shell_port, "stats", 2000).value_or("");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const std::string after = udp_request(n.shell_port, "stats", 2000).value_or("");
  ASSERT_FALSE(after.empty()) << p.log();
  const double ticks = stat_number(after, "loop.ticks");
  const double skipped = stat_number(after, "loop.skipped");
  const double time_s = stat_number(after, "loop.time_s");
  // Tick 0 is at t = 0; each later tick or skipped deadline is 1/20 s. The shell reads the figures while the
  // loop runs: allow one tick between them.
  EXPECT_NEAR(time_s * 20, ticks - 1 + skipped, 1.0) << after;
  EXPECT_GT(ticks, stat_number(before, "loop.ticks")) << "the loop stopped ticking: " << after;
  EXPECT_NE(p.log().find("SIGHUP: configuration reloaded"), std::string::npos) << p.log();
}

// Tests that `stats` while SIGHUPs reload the configuration is race-free: the shell thread never reads what
// the loop thread replaces. A data race shows under ThreadSanitizer (scripts/test tsan builds flotillad with
// it: its report goes to the log and the exit code becomes 66); in other builds this checks that nothing
// breaks.
TEST(DaemonLifecycle, StatsDuringReloadsIsRaceFree) {
  const std::string dir = make_temp_dir("e2e");
  const std::string conf = dir + "/d.conf";
  Node n{"boat10", free_udp_port(), free_udp_port()};
  std::ofstream(conf) << "loop.hz = 100\nsend.hz = 4\n";
  auto args = daemon_args(n, {}, conf);
  auto at = std::find(args.begin(), args.end(), "loop.hz=50");  // let the file own loop.hz
  ASSERT_NE(at, args.end());
  args.erase(at - 1, at + 1);
  Process p(args, dir + "/log");
  ASSERT_TRUE(wait_ready(n.shell_port)) << p.log();
  int replies = 0;
  for (int i = 0; i < 100; ++i) {
    p.signal(SIGHUP);
    for (int k = 0; k < 3; ++k) replies += udp_request(n.shell_port, "stats", 500).has_value() ? 1 : 0;
  }
  EXPECT_GT(replies, 0);
  p.signal(SIGTERM);
  EXPECT_EQ(p.wait(10000), 0) << p.log();
  EXPECT_EQ(p.log().find("ThreadSanitizer"), std::string::npos) << p.log();
}

// Tests that shell.allow_set, a live key, takes effect on SIGHUP: set works, then is refused after the
// reload.
TEST(DaemonLifecycle, SighupAppliesShellAllowSet) {
  const std::string dir = make_temp_dir("e2e");
  const std::string conf = dir + "/d.conf";
  Node n{"boat5", free_udp_port(), free_udp_port()};
  std::ofstream(conf) << "shell.allow_set = true\n";
  auto args = daemon_args(n, {}, conf);
  // Let the file own shell.allow_set (--set would win).
  auto at = std::find(args.begin(), args.end(), "shell.allow_set=true");
  ASSERT_NE(at, args.end());
  args.erase(at - 1, at + 1);
  Process p(args, dir + "/log");
  ASSERT_TRUE(wait_ready(n.shell_port)) << p.log();
  EXPECT_EQ(udp_request(n.shell_port, "set note 1").value_or("none"), "note=1\n");

  std::ofstream(conf, std::ios::trunc) << "shell.allow_set = false\n";
  p.signal(SIGHUP);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(udp_request(n.shell_port, "set note 2").value_or("none"),
            "ERR set disabled (shell.allow_set=false)\n")
      << p.log();
  EXPECT_EQ(wait_for(n.shell_port, "note", "1", 500), "note=1");
}

// Tests that one forged gossip record with clock 2^64 - 1 is refused and shows in `stats`
// (transport.records_clock_ahead), the honest record beside it is applied, and the daemon's Lamport clock
// stays small (it used to wrap, after which every write of the daemon lost) (issue 15, defect 16).
TEST(DaemonGossip, RecordWithAClockFarAheadIsRefusedAndCounted) {
  const std::string dir = make_temp_dir("e2e");
  const Node n{"boat1", free_udp_port(), free_udp_port()};
  Process p(daemon_args(n, {}), dir + "/boat1.log");
  ASSERT_TRUE(wait_ready(n.shell_port)) << p.log();

  kb::GossipHeader h;
  h.domain = "flotilla";
  h.sender = kb::writer_id_for("forger");
  h.epoch = 1;
  uint64_t sequence = 1;
  const std::vector<kb::Record> records{kb::Record{"fleet.forged", int64_t{1}, {UINT64_MAX, h.sender}},
                                        kb::Record{"fleet.honest", int64_t{7}, {3, h.sender}}};
  const std::vector<uint8_t> d = kb::pack_datagrams(h, records, 1200, nullptr, sequence).datagrams.at(0);
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(n.gossip_port);
  ::inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
  ASSERT_EQ(::sendto(fd, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof(to)),
            static_cast<ssize_t>(d.size()));
  ::close(fd);

  EXPECT_EQ(wait_for(n.shell_port, "fleet.honest", "7"), "fleet.honest=7") << p.log();
  const std::string stats = udp_request(n.shell_port, "stats", 2000).value_or("");
  EXPECT_NE(stats.find("\ntransport.records_clock_ahead=1\n"), std::string::npos) << stats;
  EXPECT_GE(stat_number(stats, "kb.clock"), 3.0) << stats;
  EXPECT_LT(stat_number(stats, "kb.clock"), 4294967296.0) << stats;
  auto forged = udp_request(n.shell_port, "get fleet.forged");
  ASSERT_TRUE(forged.has_value());
  EXPECT_EQ(forged->find("fleet.forged=1"), std::string::npos) << *forged;
}

// Tests that two daemons started with the same agent.id (the shipped config sets boat1 everywhere) each
// notice the other: one warning in the log, and transport.rejected_duplicate_id counts its datagrams in
// `stats` (issue 15, defect 18).
TEST(DaemonGossip, DuplicateAgentIdIsLoggedOnceAndCounted) {
  const std::string dir = make_temp_dir("e2e");
  // Twice in fresh-clone CI runs (never alone, never in 30 targeted runs, loaded or not) daemon a heard
  // nothing from b for 5 s; a port taken by another test's process between free_udp_port() and bind is the
  // suspect. A pair that shows no duplicate within 3 s is therefore started again on new ports, printing
  // both logs and both stats; the last attempt asserts.
  constexpr int kAttempts = 3;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const bool last = attempt + 1 == kAttempts;
    const Node a{"boat1", free_udp_port(), free_udp_port()};
    const Node b{"boat1", free_udp_port(), free_udp_port()};
    const std::string tag = std::to_string(attempt);
    Process pa(daemon_args(a, {b}), dir + "/a" + tag + ".log");
    Process pb(daemon_args(b, {a}), dir + "/b" + tag + ".log");
    ASSERT_TRUE(wait_ready(a.shell_port)) << pa.log();
    ASSERT_TRUE(wait_ready(b.shell_port)) << pb.log();
    std::string report;  // why this attempt did not see both daemons count the other
    for (const auto& [node, process] : {std::pair{&a, &pa}, std::pair{&b, &pb}}) {
      double counted = 0;
      std::string stats;
      for (int i = 0; i < (last ? 100 : 60) && counted < 2; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        stats = udp_request(node->shell_port, "stats", 500).value_or("");
        counted = stat_number(stats, "transport.rejected_duplicate_id");
      }
      if (counted < 2)
        report += "daemon " + std::string(node == &a ? "a" : "b") + " counted " + std::to_string(counted) +
                  "; its stats:\n" + stats + "\nits log:\n" + process->log();
    }
    if (!report.empty() && !last) {
      std::fprintf(stderr, "attempt %d saw no duplicate; new ports:\n%sthe other log:\n%s%s\n", attempt,
                   report.c_str(), pa.log().c_str(), pb.log().c_str());
      continue;
    }
    EXPECT_EQ(report, "");
    const std::string warning = "two agents share one agent.id";
    for (const Process* process : {&pa, &pb}) {
      const std::string log = process->log();
      const size_t first = log.find(warning);
      ASSERT_NE(first, std::string::npos) << log;
      EXPECT_EQ(log.find(warning, first + 1), std::string::npos) << "logged more than once:\n" << log;
    }
    return;
  }
}

std::string read_doc(const std::string& name) {
  std::ifstream in(std::string(FLOTILLA_SOURCE_DIR) + "/docs/" + name);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Tests that `stats` shows every transport counter (ignored_own and records_too_large were missing) and that
// every line it prints is documented: transport.* in docs/PROTOCOL.md, the others in docs/SHELL.md
// (issue 15, defect 15).
TEST(DaemonShell, StatsShowsEveryCounterAndEachIsDocumented) {
  const std::string dir = make_temp_dir("e2e");
  const Node n{"boat1", free_udp_port(), free_udp_port()};
  Process p(daemon_args(n, {}), dir + "/boat1.log");
  ASSERT_TRUE(wait_ready(n.shell_port)) << p.log();
  const std::string stats = "\n" + udp_request(n.shell_port, "stats", 2000).value_or("");
  for (const kb::TransportCounterField& f : kb::kTransportCounterFields)
    EXPECT_NE(stats.find("\ntransport." + std::string(f.name) + "="), std::string::npos) << f.name << stats;

  const std::string protocol = read_doc("PROTOCOL.md"), shell = read_doc("SHELL.md");
  ASSERT_FALSE(protocol.empty());
  ASSERT_FALSE(shell.empty());
  size_t lines = 0;
  for (size_t at = 1; at < stats.size();) {
    const size_t eol = stats.find('\n', at);
    const std::string key = stats.substr(at, stats.find('=', at) - at);
    at = eol == std::string::npos ? stats.size() : eol + 1;
    ++lines;
    if (key.starts_with("transport.")) {
      EXPECT_NE(protocol.find("`" + key.substr(10) + "`"), std::string::npos) << key << " not in PROTOCOL.md";
    } else {
      EXPECT_NE(shell.find("`" + key + "`"), std::string::npos) << key << " not in SHELL.md";
    }
  }
  EXPECT_GT(lines, 40u) << stats;
}

// Tests that the daemon's shell refuses writes to what the daemon publishes itself (they used to reply
// success and be overwritten at the next tick) and keeps other agent keys writable (issue 15, defect 13).
TEST(DaemonShell, SetRefusesKeysTheDaemonOwns) {
  const std::string dir = make_temp_dir("e2e");
  const Node n{"boat1", free_udp_port(), free_udp_port()};
  Process p(daemon_args(n, {}), dir + "/boat1.log");
  ASSERT_TRUE(wait_ready(n.shell_port)) << p.log();
  for (const std::string key :
       {"agent.boat1.speed", "agent.boat1.location", "agent.boat1.algorithm.active"}) {
    const std::string reply = udp_request(n.shell_port, "set " + key + " 1.5").value_or("");
    EXPECT_TRUE(reply.starts_with("ERR key \"" + key + "\": this daemon ")) << reply;
  }
  EXPECT_EQ(udp_request(n.shell_port, "set agent.boat1.note 1.5").value_or(""), "agent.boat1.note=1.5\n");
  EXPECT_EQ(udp_request(n.shell_port, "set agent.boat2.speed 1.5").value_or(""), "agent.boat2.speed=1.5\n");
}

// Tests that under journald (JOURNAL_STREAM names the daemon's stderr) every line carries its priority, the
// transport's UNAUTHENTICATED warning comes through the logger at warning priority, and a switch the loop
// refuses (a bad name written to agent.<id>.algorithm) is logged (issue 15, defect 21).
TEST(DaemonLogging, JournalPrioritiesAndTheWarningsThatWereMissing) {
  const std::string dir = make_temp_dir("e2e");
  const std::string log_path = dir + "/boat1.log";
  { std::ofstream create(log_path); }
  struct stat st {};
  ASSERT_EQ(::stat(log_path.c_str(), &st), 0);
  const std::string stream = std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino);
  const Node n{"boat1", free_udp_port(), free_udp_port()};
  Process p(daemon_args(n, {}), log_path, {"JOURNAL_STREAM=" + stream});
  ASSERT_TRUE(wait_ready(n.shell_port)) << p.log();
  ASSERT_EQ(udp_request(n.shell_port, "set agent.boat1.algorithm \"no-such-algorithm\"").value_or(""),
            "agent.boat1.algorithm=\"no-such-algorithm\"\n");
  std::string log;
  for (int i = 0; i < 100 && log.find("switch refused") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    log = p.log();
  }
  EXPECT_NE(log.find("<4>flotillad[boat1] warn: gossip: agent boat1 domain flotilla is UNAUTHENTICATED"),
            std::string::npos)
      << log;
  EXPECT_NE(
      log.find("<4>flotillad[boat1] warn: algorithm: switch refused, null keeps running: unknown algorithm "),
      std::string::npos)
      << log;
  EXPECT_NE(log.find("<6>flotillad[boat1] info: "), std::string::npos) << log;
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    EXPECT_TRUE(line.size() > 3 && line[0] == '<' && line[2] == '>') << "no priority: " << line;
  }
}

// Tests that `flotillad --generate-key FILE` writes a key the daemon then accepts as transport.key_file, and
// refuses (exit 1) to overwrite it (issue 15, defect 22).
TEST(DaemonConfig, GenerateKeyWritesAKeyTheDaemonAccepts) {
  const std::string dir = make_temp_dir("e2e");
  const std::string key = dir + "/fleet.key";
  {
    Process gen({FLOTILLAD_PATH, "--generate-key", key}, dir + "/gen.log");
    EXPECT_EQ(gen.wait(5000), 0) << gen.log();
    EXPECT_NE(gen.log().find("new fleet key written"), std::string::npos) << gen.log();
  }
  { std::ofstream(dir + "/empty.conf") << "# nothing\n"; }
  Process check({FLOTILLAD_PATH, "--check-config", dir + "/empty.conf", "--set", "transport.key_file=" + key},
                dir + "/check.log");
  EXPECT_EQ(check.wait(5000), 0) << check.log();
  Process again({FLOTILLAD_PATH, "--generate-key", key}, dir + "/again.log");
  EXPECT_EQ(again.wait(5000), 1) << again.log();
  EXPECT_NE(again.log().find("never overwritten"), std::string::npos) << again.log();
}

}  // namespace
}  // namespace flotilla::testing
