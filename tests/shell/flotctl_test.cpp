#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <fstream>
#include <sstream>

#include "daemon/shell_commands.h"
#include "daemon/shell_server.h"
#include "flotilla/version.h"
#include "shell_server_test.h"
#include "shell_test_support.h"
#include "tests/support/test_files.h"

extern char** environ;

namespace flotilla::daemon {
namespace {

using flotilla::testing::file_text;
using testing::lines_of;
using testing::TempDir;
using testing::test_key;
using testing::write_key_file;

struct ProcessResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs the built flotctl with `args` (stdin from `input`), under the cross emulator if there is one.
ProcessResult run_flotctl(const std::vector<std::string>& args, const std::string& input = "") {
  TempDir dir;
  const std::string in_path = dir.path() + "/in", out_path = dir.path() + "/out",
                    err_path = dir.path() + "/err";
  std::ofstream(in_path) << input;
  std::vector<std::string> argv_s;
  if (std::string(FLOTCTL_EMULATOR).size() > 0) argv_s.push_back(FLOTCTL_EMULATOR);
  argv_s.push_back(FLOTCTL_PATH);
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, in_path.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  pid_t pid = -1;
  ProcessResult run;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) == 0) {
    int status = 0;
    if (::waitpid(pid, &status, 0) == pid && WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
  }
  posix_spawn_file_actions_destroy(&actions);
  run.out = file_text(out_path);
  run.err = file_text(err_path);
  return run;
}

class FlotctlTest : public testing::ShellServerTest {
 protected:
  void start(ShellConfig cfg = {}) {
    ASSERT_NO_FATAL_FAILURE(ShellServerTest::start(cfg));
    port_ = std::to_string(server_->bound_port());
  }
  std::string port_;  // as flotctl's -p takes it
};

constexpr char kLocation[] = "agent.boat1.location=[1.5,2.0]\n";

// Tests that a reply is printed and exits 0.
TEST_F(FlotctlTest, ExitsZeroOnAReply) {
  start();
  ProcessResult r = run_flotctl({"-p", port_, "get", "agent.boat1.location"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "agent.boat1.location=[1.5,2.0]\n");
}

// Tests that an ERR reply is printed and exits 1.
TEST_F(FlotctlTest, ExitsOneOnAnErrReply) {
  start();
  ProcessResult r = run_flotctl({"-p", port_, "get", "nope"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.out, "ERR no such key: nope\n");
}

// Tests that no answer within the timeout exits 2 with a message on stderr.
TEST_F(FlotctlTest, ExitsTwoWithoutAnAnswer) {
  // A bound socket that never answers.
  std::unique_ptr<ShellServer> silent;
  ASSERT_TRUE(ShellServer::create(kb_, {}, {}, silent).ok());  // created, never started
  ProcessResult r =
      run_flotctl({"-p", std::to_string(silent->bound_port()), "--timeout-ms", "200", "get", "x"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no answer from 127.0.0.1:"), std::string::npos) << r.err;
}

// Tests that a usage error exits 2 with the problem on stderr, and --help prints to stdout and exits 0.
TEST_F(FlotctlTest, UsageErrorsAndHelp) {
  ProcessResult bad = run_flotctl({"-p", "abc", "get", "x"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("-p \"abc\": want a port 1..65535"), std::string::npos) << bad.err;
  ProcessResult help = run_flotctl({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_TRUE(help.out.starts_with("usage: flotctl")) << help.out;
  for (const auto& c : shell_commands()) EXPECT_NE(help.out.find(c.usage), std::string::npos) << c.usage;
}

// Tests that --key signs requests so a keyed shell accepts a set.
TEST_F(FlotctlTest, SignsRequestsWithKey) {
  TempDir dir;
  ShellConfig cfg;
  cfg.allow_set = true;
  cfg.key_file = write_key_file(dir.path() + "/key", test_key());
  start(cfg);
  EXPECT_EQ(run_flotctl({"-p", port_, "set", "x", "5"}).exit_code, 1) << "unsigned set must be refused";
  ProcessResult r = run_flotctl({"-p", port_, "--key", cfg.key_file, "set", "x", "5"});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(kb_.get("x"), kb::Value(int64_t{5}));
}

// Tests that flotctl follows list pages and prints every key once, without the more= lines.
TEST_F(FlotctlTest, FollowsListPages) {
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(kb_.set("p.key" + std::to_string(1000 + k), int64_t{k}).ok());
  start();
  ProcessResult r = run_flotctl({"-p", port_, "list", "p."});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  int count = 0;
  for (std::string line; std::getline(lines, line); ++count) {
    EXPECT_EQ(line, "p.key" + std::to_string(1000 + count) + "=" + std::to_string(count));
  }
  EXPECT_EQ(count, 200);
}

// Tests the prompt without a TTY: requests from stdin, !! repeats the last one, quit ends with 0.
TEST_F(FlotctlTest, ReadsRequestsFromStdin) {
  start();
  ProcessResult r = run_flotctl({"-p", port_}, "get agent.boat1.location\n!!\nquit\nget never.sent\n");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "agent.boat1.location=[1.5,2.0]\nagent.boat1.location=[1.5,2.0]\n");
}

// Tests that -h is the host, as in redis-cli (it used to be help).
TEST_F(FlotctlTest, ShortHIsTheHost) {
  start();
  ProcessResult r = run_flotctl({"-h", "127.0.0.1", "-p", port_, "get", "agent.boat1.location"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, kLocation);
}

// Tests that --host takes its value attached (--host=HOST) or as the next word, and -H still works.
TEST_F(FlotctlTest, LongHostWithAndWithoutEquals) {
  start();
  for (const std::vector<std::string>& host :
       {std::vector<std::string>{"--host=127.0.0.1"}, {"--host", "127.0.0.1"}, {"-H", "127.0.0.1"}}) {
    std::vector<std::string> args = host;
    args.insert(args.end(), {"-p", port_, "get", "agent.boat1.location"});
    ProcessResult r = run_flotctl(args);
    EXPECT_EQ(r.exit_code, 0) << host[0] << ": " << r.err;
    EXPECT_EQ(r.out, kLocation) << host[0];
  }
}

// What a static build (the ARM ones: static glibc cannot resolve names) says for a host name.
constexpr const char* kNumericOnly = "this static build takes numeric IPv4 addresses only";

// Tests that a host name is looked up: localhost reaches the shell on 127.0.0.1 (a static build refuses
// it in one line instead).

TEST_F(FlotctlTest, HostNameLocalhostResolves) {
  start();
  ProcessResult r = run_flotctl({"-h", "localhost", "-p", port_, "get", "agent.boat1.location"});
  if (r.err.find(kNumericOnly) != std::string::npos) {  // a static (ARM) build: names are refused, clearly
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
    return;
  }
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, kLocation);
}

// Tests that a name that does not resolve is one error line naming the host, and exit 2 (.invalid never
// resolves, RFC 6761).
TEST_F(FlotctlTest, UnknownHostNameIsOneClearError) {
  ProcessResult r = run_flotctl({"-h", "no-such-boat.invalid", "get", "x"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  ASSERT_EQ(lines_of(r.err).size(), 1u) << r.err;
  const bool numeric_only = r.err.find(kNumericOnly) != std::string::npos;  // a static (ARM) build
  EXPECT_TRUE(r.err.starts_with("flotctl: host \"no-such-boat.invalid\"") &&
              (numeric_only || r.err.find("does not resolve to an IPv4 address") != std::string::npos))
      << r.err;
}

// Tests the getopt_long spellings of the port: -pPORT, --port PORT, --port=PORT.
TEST_F(FlotctlTest, PortSpellings) {
  start();
  for (const std::vector<std::string>& port :
       {std::vector<std::string>{"-p" + port_}, {"--port", port_}, {"--port=" + port_}}) {
    std::vector<std::string> args = port;
    args.insert(args.end(), {"get", "agent.boat1.location"});
    ProcessResult r = run_flotctl(args);
    EXPECT_EQ(r.exit_code, 0) << port[0] << ": " << r.err;
    EXPECT_EQ(r.out, kLocation) << port[0];
  }
}

// Tests that options stop at the command: a negative number in it is a value, not an option.
TEST_F(FlotctlTest, NegativeNumberInTheCommandIsNotAnOption) {
  ShellConfig cfg;
  cfg.allow_set = true;
  start(cfg);
  ProcessResult r = run_flotctl({"--port=" + port_, "--timeout-ms=2000", "set", "a.b", "-3"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "a.b=-3\n");
  EXPECT_EQ(kb_.get("a.b"), kb::Value(int64_t{-3}));
}

// Tests that help is --help or -?, and -h alone is a usage error that says where help went.
TEST_F(FlotctlTest, HelpIsLongOrQuestionMark) {
  for (const char* help : {"--help", "-?"}) {
    ProcessResult r = run_flotctl({help});
    EXPECT_EQ(r.exit_code, 0) << help;
    EXPECT_TRUE(r.out.starts_with("usage: flotctl [-h HOST]")) << help << ": " << r.out;
  }
  ProcessResult bare_h = run_flotctl({"-h"});
  EXPECT_EQ(bare_h.exit_code, 2);
  EXPECT_TRUE(bare_h.err.starts_with("flotctl: -h needs a value (HOST); help is --help\n")) << bare_h.err;
  ProcessResult unknown = run_flotctl({"--bogus", "get", "x"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_TRUE(unknown.err.starts_with("flotctl: unknown option --bogus\n")) << unknown.err;
}

// Tests that --version prints the build's version (project(flotilla VERSION ...)) and exits 0.
TEST_F(FlotctlTest, VersionPrintsTheBuildVersion) {
  ProcessResult r = run_flotctl({"--version"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, std::string("flotctl ") + kVersion + "\n");
}

// Tests that in batch mode every request runs and an ERR reply makes the exit code 1, even when later
// requests succeed.
TEST_F(FlotctlTest, BatchExitsOneAfterAnErrReply) {
  start();
  ProcessResult r = run_flotctl({"-p", port_}, "get nope\nget agent.boat1.location\n");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.out, std::string("ERR no such key: nope\n") + kLocation);
}

// Tests that in batch mode a request without an answer makes the exit code 2.
TEST_F(FlotctlTest, BatchExitsTwoWhenARequestGotNoAnswer) {
  std::unique_ptr<ShellServer> silent;
  ASSERT_TRUE(ShellServer::create(kb_, {}, {}, silent).ok());  // created, never started
  ProcessResult r =
      run_flotctl({"-p", std::to_string(silent->bound_port()), "--timeout-ms", "200"}, "get x\nget y\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines_of(r.err).size(), 2u) << r.err;
}

}  // namespace
}  // namespace flotilla::daemon
