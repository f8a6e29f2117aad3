#include <gtest/gtest.h>

#include <set>

#include "daemon/shell_commands.h"
#include "daemon/shell_server.h"
#include "shell_server_test.h"
#include "shell_test_support.h"

namespace flotilla::daemon {
namespace {

using testing::lines_of;
using testing::TempDir;
using testing::test_key;
using testing::write_key_file;

class ShellExecuteTest : public testing::ShellTest {
 protected:
  // A server (not started) over kb_ with `cfg`; its hooks record the last algorithm switch.
  std::unique_ptr<ShellServer> make(ShellConfig cfg = {}) {
    ShellHooks hooks;
    hooks.stats = [] { return std::string("loop.ticks=12\ntransport.sent=3"); };
    hooks.switch_algorithm = [this](const std::string& name, const AlgorithmArgs& args) {
      if (name == "bogus") return Status::error("algorithm \"bogus\": unknown (known: hold, line)");
      switched_name_ = name;
      switched_args_ = args;
      return Status();
    };
    return create_server(cfg, std::move(hooks));
  }

  std::string switched_name_;
  AlgorithmArgs switched_args_;
};

ShellConfig with_set() {
  ShellConfig cfg;
  cfg.allow_set = true;
  return cfg;
}

// Tests that get prints KEY=VALUE in the value text form, with or without a trailing newline.
TEST_F(ShellExecuteTest, GetPrintsTheValue) {
  ASSERT_TRUE(kb_.set("agent.boat1.location", std::vector<double>{1.5, 2.0}).ok());
  auto server = make();
  EXPECT_EQ(run(*server, "get agent.boat1.location"), "agent.boat1.location=[1.5,2.0]\n");
  EXPECT_EQ(run(*server, "get agent.boat1.location\r\n"), "agent.boat1.location=[1.5,2.0]\n");
}

// Tests that get of an unset key is an ERR naming it, and that get without a key prints the usage.
TEST_F(ShellExecuteTest, GetErrors) {
  auto server = make();
  EXPECT_EQ(run(*server, "get nope"), "ERR no such key: nope\n");
  EXPECT_EQ(run(*server, "get"), "ERR usage: get KEY\n");
  EXPECT_EQ(server->counters().errors, 2u);
  EXPECT_EQ(server->counters().requests, 2u);
}

// Tests that list prints only the keys with the prefix, sorted, and nothing when none match.
TEST_F(ShellExecuteTest, ListPrintsSortedKeysWithThePrefix) {
  ASSERT_TRUE(kb_.set("agent.b.x", int64_t{2}).ok());
  ASSERT_TRUE(kb_.set("agent.a.x", std::string("hi")).ok());
  ASSERT_TRUE(kb_.set("swarm.size", int64_t{3}).ok());
  auto server = make();
  EXPECT_EQ(run(*server, "list agent."), "agent.a.x=\"hi\"\nagent.b.x=2\n");
  EXPECT_EQ(run(*server, "list"), "agent.a.x=\"hi\"\nagent.b.x=2\nswarm.size=3\n");
  EXPECT_EQ(run(*server, "list zzz"), "");
  EXPECT_EQ(run(*server, "list after agent.a.x"), "agent.b.x=2\nswarm.size=3\n");
  EXPECT_EQ(run(*server, "list a b"), "ERR usage: list [PREFIX] [after KEY]\n");
}

// Tests that a 500-key list pages into replies that each fit a datagram and together list every key once.
TEST_F(ShellExecuteTest, ListPagesCoverEveryKeyOnce) {
  for (int k = 0; k < 500; ++k) {
    ASSERT_TRUE(kb_.set("agent.boat" + std::to_string(k) + ".location",
                        std::vector<double>{1.25, -2.5, static_cast<double>(k)})
                    .ok());
  }
  ASSERT_TRUE(kb_.set("other.key", int64_t{1}).ok());
  auto server = make();
  std::multiset<std::string> seen;
  std::string request = "list agent.";
  int pages = 0;
  while (!request.empty() && pages < 1000) {
    const std::string reply = run(*server, request);
    ++pages;
    ASSERT_LE(reply.size(), kMaxShellDatagramBytes);
    ASSERT_FALSE(reply.starts_with("ERR")) << reply;
    request.clear();
    for (const auto& line : lines_of(reply)) {
      if (line.starts_with("more=")) {
        request = line.substr(5);
        continue;
      }
      seen.insert(line.substr(0, line.find('=')));
    }
  }
  EXPECT_GT(pages, 10);
  EXPECT_EQ(seen.size(), 500u);
  EXPECT_EQ(std::set<std::string>(seen.begin(), seen.end()).size(), 500u) << "a key was listed twice";
  EXPECT_EQ(seen.count("other.key"), 0u);
}

// Tests that set is refused while shell.allow_set is false.
TEST_F(ShellExecuteTest, SetDisabledByDefault) {
  auto server = make();
  EXPECT_EQ(run(*server, "set x 1"), "ERR set disabled (shell.allow_set=false)\n");
  EXPECT_FALSE(kb_.get("x").has_value());
}

// Tests that set writes the parsed value (strings may hold spaces) and echoes it.
TEST_F(ShellExecuteTest, SetWritesTheParsedValue) {
  auto server = make(with_set());
  EXPECT_EQ(run(*server, "set agent.boat1.speed 1.5"), "agent.boat1.speed=1.5\n");
  EXPECT_EQ(kb_.get("agent.boat1.speed"), kb::Value(1.5));
  EXPECT_EQ(run(*server, "set note \"two words\""), "note=\"two words\"\n");
  EXPECT_EQ(kb_.get("note"), kb::Value(std::string("two words")));
}

// Tests that set refuses, with one ERR naming the key, a key the daemon says it owns (it would overwrite the
// write at once), and writes nothing (issue 15, defect 13).
TEST_F(ShellExecuteTest, SetRefusesAKeyTheDaemonOwns) {
  ShellHooks hooks;
  hooks.owned_key = [](std::string_view key) {
    return key == "agent.boat1.speed" ? std::string("published every tick") : std::string();
  };
  std::unique_ptr<ShellServer> server;
  ASSERT_TRUE(ShellServer::create(kb_, with_set(), std::move(hooks), server).ok());
  ASSERT_TRUE(kb_.set("agent.boat1.speed", kb::Value(0.5)).ok());
  EXPECT_EQ(run(*server, "set agent.boat1.speed 1.5"),
            "ERR key \"agent.boat1.speed\": published every tick\n");
  EXPECT_EQ(kb_.get("agent.boat1.speed"), kb::Value(0.5));
  EXPECT_EQ(run(*server, "set agent.boat1.note 1.5"), "agent.boat1.note=1.5\n");
}

// Tests that set refuses a write that would change a key's type, naming both types (with the double
// spelling of an integer), and keeps the old value; the same type is still written (issue 15, defect 13).
TEST_F(ShellExecuteTest, SetRefusesATypeChange) {
  auto server = make(with_set());
  ASSERT_EQ(run(*server, "set fleet.speed 2.5"), "fleet.speed=2.5\n");
  EXPECT_EQ(run(*server, "set fleet.speed 3"),
            "ERR key \"fleet.speed\" holds double, not int64: set may not change a key's type (write 3.0)\n");
  EXPECT_EQ(run(*server, "set fleet.speed \"fast\""),
            "ERR key \"fleet.speed\" holds double, not string: set may not change a key's type\n");
  EXPECT_EQ(run(*server, "set fleet.speed [1,2]"),
            "ERR key \"fleet.speed\" holds double, not int64[]: set may not change a key's type\n");
  EXPECT_EQ(kb_.get("fleet.speed"), kb::Value(2.5));
  EXPECT_EQ(run(*server, "set fleet.speed 3.0"), "fleet.speed=3.0\n");
  ASSERT_EQ(run(*server, "set fleet.path [1.5,2.5]"), "fleet.path=[1.5,2.5]\n");
  EXPECT_EQ(run(*server, "set fleet.path [1,2]"),
            "ERR key \"fleet.path\" holds double[], not int64[]: set may not change a key's type (write "
            "[1.0,2.0])\n");
}

// Tests that a set whose echo cannot fit one datagram says it was written (it used to reply ERR after the
// write), naming the size of the value's text instead of echoing it.
TEST_F(ShellExecuteTest, SetTooLongToEchoSaysItWasWritten) {
  auto server = make(with_set());
  std::string values;  // 1e22 prints back as 1e+22: the echo is longer than the request
  for (int i = 0; i < 270; ++i) values += (i == 0 ? "" : ",") + std::string("1e22");
  const std::string request = "set big [" + values + "]";
  ASSERT_LE(request.size(), kMaxShellDatagramBytes);
  EXPECT_EQ(run(*server, request), "big=<written, too long to echo: 1621 bytes>\n");
  const auto held = kb_.get("big");
  ASSERT_TRUE(held.has_value());
  EXPECT_EQ(std::get<std::vector<double>>(*held).size(), 270u);
}

// Tests that control bytes in a key, a command name, an algorithm argument or a mac timestamp are escaped in
// the ERR reply (\xHH, as value errors already were), never echoed raw: one clean line a terminal can show.
TEST_F(ShellExecuteTest, ErrorsEscapeControlBytes) {
  auto server = make(with_set());
  EXPECT_EQ(run(*server, "get bad\x1b[2Jkey"),
            "ERR key \"bad\\x1b[2Jkey\": key has a space, control or "
            "non-ASCII byte\n");
  EXPECT_EQ(run(*server, "set k\x07 1"), "ERR key \"k\\x07\": key has a space, control or non-ASCII byte\n");
  EXPECT_EQ(run(*server,
                "fro\x08"
                "b"),
            "ERR unknown command \"fro\\x08b\" (try help)\n");
  EXPECT_EQ(run(*server, "algorithm hold x\x1b"), "ERR algorithm: argument \"x\\x1b\" is not k=v\n");
  for (const std::string& reply : {run(*server, "get \x01\x02\x7f"), run(*server, "mac 1\x1b 00 get x")}) {
    for (const char c : reply.substr(0, reply.size() - 1))
      EXPECT_TRUE(c >= 0x20 && c < 0x7f) << "raw byte " << int(c) << " in " << reply;
  }
}

// Tests that a bad value or key is one ERR naming it, and leaves the KB alone.
TEST_F(ShellExecuteTest, SetRejectsBadValuesAndKeys) {
  auto server = make(with_set());
  EXPECT_EQ(run(*server, "set x [1,x]"), "ERR value \"[1,x]\": element 2 is not a number\n");
  EXPECT_EQ(run(*server, "set " + std::string(300, 'k') + " 1").rfind("ERR key \"kkk", 0), 0u);
  EXPECT_EQ(run(*server, "set x"), "ERR usage: set KEY VALUE\n");
  EXPECT_FALSE(kb_.get("x").has_value());
}

// Tests that algorithm needs allow_set, passes name and k=v arguments to the hook, and reports its failure.
TEST_F(ShellExecuteTest, AlgorithmCallsTheHook) {
  auto disabled = make();
  EXPECT_EQ(run(*disabled, "algorithm line"), "ERR algorithm disabled (shell.allow_set=false)\n");
  auto server = make(with_set());
  EXPECT_EQ(run(*server, "algorithm line buffer=2 distance=0.5"), "algorithm=\"line\"\n");
  EXPECT_EQ(switched_name_, "line");
  EXPECT_EQ(switched_args_, (AlgorithmArgs{{"buffer", "2"}, {"distance", "0.5"}}));
  EXPECT_EQ(run(*server, "algorithm bogus"), "ERR algorithm \"bogus\": unknown (known: hold, line)\n");
  EXPECT_EQ(run(*server, "algorithm line nonsense"), "ERR algorithm: argument \"nonsense\" is not k=v\n");
  EXPECT_EQ(run(*server, "algorithm"), "ERR usage: algorithm NAME [K=V ...]\n");
}

// Tests that stats prints the daemon's lines followed by the shell's counters.
TEST_F(ShellExecuteTest, StatsIncludesHookAndShellCounters) {
  auto server = make();
  (void)run(*server, "nonsense");
  const auto lines = lines_of(run(*server, "stats"));
  ASSERT_GE(lines.size(), 7u);
  EXPECT_EQ(lines[0], "loop.ticks=12");
  EXPECT_EQ(lines[1], "transport.sent=3");
  EXPECT_EQ(lines[2], "shell.requests=2");
  EXPECT_EQ(lines[3], "shell.errors=1");
  EXPECT_EQ(lines[4], "shell.dropped_rate_limited=0");
}

// Tests that help prints one line per entry of the command table, and nothing else.
TEST_F(ShellExecuteTest, HelpListsTheCommandTable) {
  auto server = make();
  const auto lines = lines_of(run(*server, "help"));
  ASSERT_EQ(lines.size(), shell_commands().size());
  for (size_t k = 0; k < lines.size(); ++k) {
    const auto& c = shell_commands()[k];
    EXPECT_TRUE(lines[k].starts_with(std::string(c.name) + "=" + std::string(c.usage) + " -- ")) << lines[k];
    EXPECT_EQ(lines[k].ends_with("[needs allow_set]"), c.modifies) << lines[k];
  }
}

// Tests that unknown and empty requests are ERRs that point to help.
TEST_F(ShellExecuteTest, UnknownCommand) {
  auto server = make();
  EXPECT_EQ(run(*server, "frobnicate x"), "ERR unknown command \"frobnicate\" (try help)\n");
  EXPECT_EQ(run(*server, "\n"), "ERR empty request (try help)\n");
}

// Tests that a reply larger than one datagram becomes an ERR saying so.
TEST_F(ShellExecuteTest, OversizedReplyIsAnError) {
  ASSERT_TRUE(kb_.set("big", std::string(2000, 'b')).ok());
  auto server = make();
  EXPECT_NE(run(*server, "get big").find("more than one datagram holds (1400)"), std::string::npos);
  EXPECT_EQ(run(*server, "list big"), "big=<too long for list: 2002 bytes>\n");
}

// Tests that create() refuses a non-numeric host, a zero rate and a key file with a loose mode.
TEST_F(ShellExecuteTest, CreateRejectsBadConfig) {
  std::unique_ptr<ShellServer> server;
  ShellConfig cfg;
  cfg.bind_host = "localhost";
  EXPECT_EQ(ShellServer::create(kb_, cfg, {}, server).message(),
            "shell.bind_host: \"localhost\" is not a numeric IPv4 address");
  cfg = {};
  cfg.max_requests_per_s = 0;
  EXPECT_NE(ShellServer::create(kb_, cfg, {}, server).message().find("shell.max_requests_per_s"),
            std::string::npos);
  TempDir dir;
  cfg = {};
  cfg.key_file = write_key_file(dir.path() + "/key", test_key(), 0644);
  EXPECT_NE(ShellServer::create(kb_, cfg, {}, server).message().find("mode 0644"), std::string::npos);
  EXPECT_EQ(server, nullptr);
}

class ShellAuthTest : public ShellExecuteTest {
 protected:
  std::unique_ptr<ShellServer> make_keyed() {
    ShellConfig cfg = with_set();
    cfg.key_file = write_key_file(dir_.path() + "/key", test_key());
    return make(cfg);
  }
  TempDir dir_;
};

// Tests that with a key, modifying requests need a MAC and are counted as rejected without one.
TEST_F(ShellAuthTest, UnsignedSetIsRejected) {
  auto server = make_keyed();
  EXPECT_TRUE(run(*server, "set x 1").starts_with("ERR set needs a MAC"));
  EXPECT_FALSE(kb_.get("x").has_value());
  EXPECT_EQ(server->counters().rejected_unauthenticated, 1u);
}

// Tests that with a key, read-only requests need no MAC from loopback but do from elsewhere.
TEST_F(ShellAuthTest, ReadOnlyNeedsAMacOnlyFromOutside) {
  ASSERT_TRUE(kb_.set("x", int64_t{5}).ok());
  auto server = make_keyed();
  EXPECT_EQ(run(*server, "get x", /* loopback = */ true), "x=5\n");
  EXPECT_TRUE(run(*server, "get x", /* loopback = */ false).starts_with("ERR get from a non-loopback"));
  EXPECT_EQ(run(*server, sign_request(test_key(), unix_now_ms(), "get x"), false), "x=5\n");
}

// Tests that a correctly signed set is executed.
TEST_F(ShellAuthTest, SignedSetIsAccepted) {
  auto server = make_keyed();
  EXPECT_EQ(run(*server, sign_request(test_key(), unix_now_ms(), "set x 7") + "\n"), "x=7\n");
  EXPECT_EQ(kb_.get("x"), kb::Value(int64_t{7}));
  EXPECT_EQ(server->counters().rejected_unauthenticated, 0u);
}

// Tests that a wrong MAC, a stale timestamp and a replay are each refused and counted.
TEST_F(ShellAuthTest, BadStaleAndReplayedMacsAreRejected) {
  auto server = make_keyed();
  RequestKey wrong = test_key();
  wrong[5] ^= 0x40;
  EXPECT_TRUE(
      run(*server, sign_request(wrong, unix_now_ms(), "set x 1")).starts_with("ERR mac: the MAC does"));
  EXPECT_TRUE(run(*server, sign_request(test_key(), unix_now_ms() - 60'000, "set x 2"))
                  .starts_with("ERR mac: timestamp"));
  const std::string once = sign_request(test_key(), unix_now_ms(), "set x 3");
  EXPECT_EQ(run(*server, once), "x=3\n");
  EXPECT_EQ(run(*server, once), "ERR mac: replayed (this MAC was already accepted)\n");
  EXPECT_EQ(kb_.get("x"), kb::Value(int64_t{3}));
  EXPECT_EQ(server->counters().rejected_unauthenticated, 3u);
  EXPECT_EQ(server->counters().errors, 3u);
}

// Tests that a signed request to a shell without a key is refused rather than run unchecked.
TEST_F(ShellExecuteTest, SignedRequestWithoutAKeyIsRefused) {
  auto server = make(with_set());
  EXPECT_TRUE(
      run(*server, sign_request(test_key(), unix_now_ms(), "set x 1")).starts_with("ERR mac: this shell"));
  EXPECT_FALSE(kb_.get("x").has_value());
}

}  // namespace
}  // namespace flotilla::daemon
