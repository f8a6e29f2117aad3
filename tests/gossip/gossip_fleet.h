// A small fleet of gossip transports on loopback for tests: agents with their own KB, a full unicast mesh,
// and a tick that sends from every agent.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "kb/gossip_transport.h"

namespace flotilla::kb::testing {

/// One agent of a test fleet: its knowledge base and transport.
struct Agent {
  std::unique_ptr<KnowledgeBase> kb;
  std::unique_ptr<GossipTransport> t;
};

/// Agents on loopback (resync_s 0.2 s); add() creates them, mesh() links unicast ones, tick() sends.
class Fleet {
 public:
  Fleet() { agents.reserve(16); }  // references to agents stay valid while adding
  TransportConfig config(const std::string& id, TransportMode mode = TransportMode::kUnicast) const {
    TransportConfig c;
    c.agent_id = id;
    c.mode = mode;
    c.bind_host = mode == TransportMode::kUnicast ? "127.0.0.1" : "0.0.0.0";
    c.port = 0;
    c.resync_s = 0.2;
    c.broadcast = {"127.255.255.255", 0};
    c.group = {"239.255.0.1", 0};
    return c;
  }
  // Creates (and optionally starts) an agent; fails the test on error.
  Agent& add(const TransportConfig& c, bool start = true) {
    Agent a;
    a.kb = std::make_unique<KnowledgeBase>(writer_id_for(c.agent_id));
    Status s = GossipTransport::create(*a.kb, c, a.t);
    EXPECT_TRUE(s.ok()) << s.message();
    if (!s.ok()) std::abort();
    if (start) {
      EXPECT_TRUE(a.t->start().ok());
    }
    agents.push_back(std::move(a));
    return agents.back();
  }
  // Adds and starts unicast agents `ids` whose periodic resync comes every `resync_s` s, then meshes the
  // whole fleet.
  void add_meshed(std::initializer_list<const char*> ids, double resync_s) {
    for (const char* id : ids) {
      TransportConfig c = config(id);
      c.resync_s = resync_s;
      add(c);
    }
    mesh();
  }
  // Unicast: every agent sends to every other.
  void mesh() {
    for (Agent& a : agents) {
      std::vector<Endpoint> peers;
      for (Agent& b : agents) {
        if (&a != &b) peers.push_back({"127.0.0.1", b.t->bound_port()});
      }
      EXPECT_TRUE(a.t->set_peers(peers).ok());
    }
  }
  void tick(double now) {
    for (Agent& a : agents) a.t->send(now);
  }
  bool agree(std::string_view prefix, size_t expected) const {
    for (const Agent& a : agents) {
      if (a.kb->records(prefix).size() != expected ||
          a.kb->records(prefix) != agents[0].kb->records(prefix)) {
        return false;
      }
    }
    return true;
  }
  std::vector<Agent> agents;
};

}  // namespace flotilla::kb::testing
