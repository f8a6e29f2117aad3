#include "daemon/flotctl_options.h"

#include <gtest/gtest.h>

#include <vector>

namespace flotilla::daemon {
namespace {

// Parses `args`; the problem goes to `problem`.
FlotctlOptions parse(const std::vector<std::string>& args, std::string& problem) {
  FlotctlOptions o;
  problem = parse_flotctl_options(args, o);
  return o;
}

FlotctlOptions parse_ok(const std::vector<std::string>& args) {
  std::string problem;
  FlotctlOptions o = parse(args, problem);
  EXPECT_EQ(problem, "");
  return o;
}

std::string problem_of(const std::vector<std::string>& args) {
  std::string problem;
  (void)parse(args, problem);
  return problem;
}

// Tests that every spelling of a value-taking option gives the same result.
TEST(FlotctlOptions, ValueSpellings) {
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{{"-h", "boat3.local", "-p", "41001"},
                                             {"-hboat3.local", "-p41001"},
                                             {"--host", "boat3.local", "--port", "41001"},
                                             {"--host=boat3.local", "--port=41001"},
                                             {"-H", "boat3.local", "--port=41001"}}) {
    FlotctlOptions o = parse_ok(args);
    EXPECT_EQ(o.host, "boat3.local") << args[0];
    EXPECT_EQ(o.port, 41001) << args[0];
    EXPECT_EQ(o.command, "") << args[0];
  }
  FlotctlOptions o = parse_ok({"--key=/etc/k", "--timeout-ms", "250"});
  EXPECT_EQ(o.key_file, "/etc/k");
  EXPECT_EQ(o.timeout_ms, 250);
}

// Tests that options end at the first word that is not one, or at "--", so the command keeps its dashes.
TEST(FlotctlOptions, StopAtTheCommand) {
  EXPECT_EQ(parse_ok({"-p", "41001", "set", "a.b", "-3"}).command, "set a.b -3");
  EXPECT_EQ(parse_ok({"--", "-p", "x"}).command, "-p x");
  EXPECT_EQ(parse_ok({"-", "x"}).command, "- x");
  EXPECT_EQ(parse_ok({"get", "--port=1"}).port, kDefaultShellPort);
}

// Tests the flags: --help, -? (also clustered before a value-taking option), --version.
TEST(FlotctlOptions, Flags) {
  EXPECT_TRUE(parse_ok({"--help"}).help);
  EXPECT_TRUE(parse_ok({"-?"}).help);
  FlotctlOptions o = parse_ok({"-?p41001"});
  EXPECT_TRUE(o.help);
  EXPECT_EQ(o.port, 41001);
  EXPECT_TRUE(parse_ok({"--version"}).version);
  EXPECT_FALSE(parse_ok({"get", "x"}).help);
}

// Tests that each misuse is one line naming the option as typed.
TEST(FlotctlOptions, Problems) {
  EXPECT_EQ(problem_of({"-h"}), "-h needs a value (HOST); help is --help");
  EXPECT_EQ(problem_of({"--host="}), "--host needs a value (HOST)");
  EXPECT_EQ(problem_of({"--port"}), "--port needs a value (PORT)");
  EXPECT_EQ(problem_of({"-p", "abc"}), "-p \"abc\": want a port 1..65535");
  EXPECT_EQ(problem_of({"--port=0"}), "--port \"0\": want a port 1..65535");
  EXPECT_EQ(problem_of({"-p=41000"}), "-p \"=41000\": want a port 1..65535");
  EXPECT_EQ(problem_of({"--timeout-ms=0"}), "--timeout-ms \"0\": want 1..600000");
  EXPECT_EQ(problem_of({"--help=yes"}), "--help takes no value");
  EXPECT_EQ(problem_of({"--bogus", "get"}), "unknown option --bogus");
  EXPECT_EQ(problem_of({"--ho", "x"}), "unknown option --ho") << "no abbreviations";
  EXPECT_EQ(problem_of({"-x"}), "unknown option -x");
  EXPECT_EQ(problem_of({"-3"}), "unknown option -3");
}

// Tests that --help lists every option the parser takes.
TEST(FlotctlOptions, HelpListsEveryOption) {
  const std::string help = flotctl_options_help();
  for (const char* name : {"-h, --host HOST", "-p, --port PORT", "--key FILE", "--timeout-ms N", "-?, --help",
                           "--version", "-H HOST"}) {
    EXPECT_NE(help.find(name), std::string::npos) << name << "\n" << help;
  }
}

}  // namespace
}  // namespace flotilla::daemon
