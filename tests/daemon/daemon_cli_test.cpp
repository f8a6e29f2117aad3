// End-to-end: flotillad's command line (--version, attached option values) and the version in `stats`.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "flotilla/version.h"
#include "process.h"
#include "tests/support/test_files.h"

namespace flotilla::testing {
namespace {

// Tests that --version prints the build's version (project(flotilla VERSION ...)) and exits 0.
TEST(DaemonCli, VersionPrintsTheBuildVersion) {
  const std::string dir = make_temp_dir("e2e");
  Process p({FLOTILLAD_PATH, "--version"}, dir + "/log");
  EXPECT_EQ(p.wait(5000), 0) << p.log();
  EXPECT_EQ(p.log(), std::string("flotillad ") + kVersion + "\n");
}

// Tests that an option's value may be attached with '=' (getopt_long style): --check-config=FILE and
// --set=key=value read the same as when the value is the next word.
TEST(DaemonCli, AttachedOptionValues) {
  const std::string dir = make_temp_dir("e2e");
  const std::string conf = dir + "/d.conf";
  std::ofstream(conf) << "loop.hz = 20\n";
  Process ok({FLOTILLAD_PATH, "--check-config=" + conf, "--set=send.hz=5"}, dir + "/ok.log");
  EXPECT_EQ(ok.wait(5000), 0) << ok.log();
  EXPECT_EQ(ok.log(), conf + ": ok\n");
  Process bad({FLOTILLAD_PATH, "--check-config=" + conf, "--set=send.hz=0"}, dir + "/bad.log");
  EXPECT_EQ(bad.wait(5000), 2) << bad.log();
  EXPECT_NE(bad.log().find("--set: send.hz: \"0\" must be between"), std::string::npos) << bad.log();
  Process flag({FLOTILLAD_PATH, "--help=yes"}, dir + "/flag.log");
  EXPECT_EQ(flag.wait(5000), 2) << "a flag takes no value";
}

// Tests that the shell's `stats` reply carries the daemon's version as `version=`.
TEST(DaemonCli, StatsReportsTheVersion) {
  const std::string dir = make_temp_dir("e2e");
  const uint16_t shell_port = free_udp_port();
  Process p({FLOTILLAD_PATH, "--set", "agent.id=boat1", "--set", "transport.mode=none", "--set",
             "shell.port=" + std::to_string(shell_port)},
            dir + "/log");
  std::optional<std::string> stats;
  for (int i = 0; i < 100 && !stats; ++i) {
    stats = udp_request(shell_port, "stats", 100);
    if (!stats) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(stats.has_value()) << p.log();
  EXPECT_NE(stats->find("\nversion=" + std::string(kVersion) + "\n"), std::string::npos) << *stats;
  p.signal(SIGTERM);
  EXPECT_EQ(p.wait(5000), 0) << p.log();
}

}  // namespace
}  // namespace flotilla::testing
