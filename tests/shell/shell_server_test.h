// The fixtures of the shell suites: a knowledge base (agent boat1) with a shell server over it, reached
// through execute() in process (ShellTest) or over UDP once started (ShellServerTest).
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "daemon/shell_server.h"
#include "kb/knowledge_base.h"

namespace flotilla::daemon::testing {

class ShellTest : public ::testing::Test {
 protected:
  /// A server (not started) over kb_ with `cfg` and `hooks`; null, and a test failure, if create refuses.
  std::unique_ptr<ShellServer> create_server(const ShellConfig& cfg, ShellHooks hooks = {}) {
    std::unique_ptr<ShellServer> server;
    Status s = ShellServer::create(kb_, cfg, std::move(hooks), server);
    EXPECT_TRUE(s.ok()) << s.message();
    return server;
  }
  /// The reply to `request` from a loopback (or, with `loopback` false, a remote) sender without a MAC.
  static std::string run(ShellServer& server, std::string_view request, bool loopback = true) {
    return server.execute(request, loopback, /* authenticated = */ false);
  }

  kb::KnowledgeBase kb_{kb::writer_id_for("boat1")};
};

class ShellServerTest : public ShellTest {
 protected:
  /// Sets agent.boat1.location=[1.5,2.0] and starts `server_` with `cfg` on an ephemeral loopback port.
  void start(ShellConfig cfg = {}) {
    ASSERT_TRUE(kb_.set("agent.boat1.location", std::vector<double>{1.5, 2.0}).ok());
    Status s = ShellServer::create(kb_, cfg, {}, server_);
    ASSERT_TRUE(s.ok()) << s.message();
    ASSERT_TRUE(server_->start().ok());
    ASSERT_NE(server_->bound_port(), 0);
  }

  std::unique_ptr<ShellServer> server_;
};

}  // namespace flotilla::daemon::testing
