// The shell's `del KEY` (issue 15, defect 13): a deletion the fleet merges like a write, refused for the
// keys `set` refuses, so that a mistyped key can be deleted and set again with the right type.
#include <gtest/gtest.h>

#include "daemon/request_mac.h"
#include "daemon/shell_commands.h"
#include "daemon/shell_server.h"
#include "shell_server_test.h"
#include "shell_test_support.h"

namespace flotilla::daemon {
namespace {

using testing::TempDir;
using testing::test_key;
using testing::write_key_file;

class ShellDelTest : public testing::ShellTest {
 protected:
  // A server (not started) over kb_ whose daemon owns agent.boat1.speed.
  std::unique_ptr<ShellServer> make(bool allow_set = true, std::string key_file = {}) {
    ShellConfig cfg;
    cfg.allow_set = allow_set;
    cfg.key_file = std::move(key_file);
    ShellHooks hooks;
    hooks.owned_key = [](std::string_view key) {
      return key == "agent.boat1.speed" ? std::string("published every tick") : std::string();
    };
    return create_server(cfg, std::move(hooks));
  }
};

// Tests that del of a mistyped key lets set write it with another type (set alone refuses the change),
// and that the deletion is a delta the transport sends.
TEST_F(ShellDelTest, DeleteThenSetAnotherTypeSucceeds) {
  auto server = make();
  ASSERT_EQ(run(*server, "set fleet.speed \"fast\""), "fleet.speed=\"fast\"\n");
  ASSERT_TRUE(run(*server, "set fleet.speed 2.5").starts_with("ERR key \"fleet.speed\" holds string"));
  (void)kb_.collect_deltas();
  EXPECT_EQ(run(*server, "del fleet.speed"), "fleet.speed=<deleted>\n");
  const std::vector<kb::Record> deltas = kb_.collect_deltas();
  ASSERT_EQ(deltas.size(), 1u);
  EXPECT_TRUE(kb::is_deleted(deltas[0].value));
  EXPECT_EQ(run(*server, "set fleet.speed 2.5"), "fleet.speed=2.5\n");
  EXPECT_EQ(kb_.get_double("fleet.speed"), 2.5);
}

// Tests that a deleted key is absent for get and list, as a key never written.
TEST_F(ShellDelTest, GetAndListTreatADeletedKeyAsAbsent) {
  ASSERT_TRUE(kb_.set("fleet.a", int64_t{1}).ok());
  ASSERT_TRUE(kb_.set("fleet.b", int64_t{2}).ok());
  auto server = make();
  ASSERT_EQ(run(*server, "del fleet.a"), "fleet.a=<deleted>\n");
  EXPECT_EQ(run(*server, "get fleet.a"), "ERR no such key: fleet.a\n");
  EXPECT_EQ(run(*server, "list fleet."), "fleet.b=2\n");
  EXPECT_EQ(run(*server, "list after fleet"), "fleet.b=2\n");
}

// Tests that del refuses, with one ERR naming the key, a key the daemon owns and a malformed key, and
// writes nothing; a plain agent key of this daemon may be deleted.
TEST_F(ShellDelTest, RefusesKeysTheDaemonOwnsAndMalformedKeys) {
  ASSERT_TRUE(kb_.set("agent.boat1.speed", 0.5).ok());
  ASSERT_TRUE(kb_.set("agent.boat1.note", 0.5).ok());
  auto server = make();
  const uint64_t clock = kb_.clock();
  EXPECT_EQ(run(*server, "del agent.boat1.speed"), "ERR key \"agent.boat1.speed\": published every tick\n");
  EXPECT_EQ(run(*server, "del bad\x01key"),
            "ERR key \"bad\\x01key\": key has a space, control or non-ASCII byte\n");
  EXPECT_EQ(run(*server, "del " + std::string(256, 'k')),
            "ERR key \"" + std::string(64, 'k') + "...\": key longer than 255 bytes\n");
  EXPECT_EQ(kb_.clock(), clock);
  EXPECT_EQ(kb_.get_double("agent.boat1.speed"), 0.5);
  EXPECT_EQ(run(*server, "del agent.boat1.note"), "agent.boat1.note=<deleted>\n");
}

// Tests that deleting a key that is not there (never written, or already deleted) is an ERR like get's,
// writing nothing; and the usage errors.
TEST_F(ShellDelTest, AbsentKeyAndUsageErrors) {
  auto server = make();
  EXPECT_EQ(run(*server, "del fleet.none"), "ERR no such key: fleet.none\n");
  EXPECT_EQ(kb_.size(), 0u);
  ASSERT_TRUE(kb_.set("fleet.once", int64_t{1}).ok());
  ASSERT_EQ(run(*server, "del fleet.once"), "fleet.once=<deleted>\n");
  const uint64_t clock = kb_.clock();
  EXPECT_EQ(run(*server, "del fleet.once"), "ERR no such key: fleet.once\n");
  EXPECT_EQ(kb_.clock(), clock);
  EXPECT_EQ(run(*server, "del"), "ERR usage: del KEY\n");
  EXPECT_EQ(run(*server, "del a b"), "ERR usage: del KEY\n");
}

// Tests that del needs shell.allow_set, and a MAC when the shell has a key, like set.
TEST_F(ShellDelTest, NeedsAllowSetAndAMac) {
  ASSERT_TRUE(kb_.set("fleet.a", int64_t{1}).ok());
  {
    auto server = make(/* allow_set = */ false);
    EXPECT_EQ(run(*server, "del fleet.a"), "ERR del disabled (shell.allow_set=false)\n");
  }
  TempDir dir;
  auto server = make(/* allow_set = */ true, write_key_file(dir.path() + "/key", test_key()));
  EXPECT_TRUE(run(*server, "del fleet.a").starts_with("ERR del needs a MAC")) << run(*server, "del fleet.a");
  EXPECT_EQ(kb_.get_int("fleet.a"), 1);
  EXPECT_EQ(run(*server, sign_request(test_key(), unix_now_ms(), "del fleet.a")), "fleet.a=<deleted>\n");
  EXPECT_FALSE(kb_.get("fleet.a").has_value());
}

}  // namespace
}  // namespace flotilla::daemon
