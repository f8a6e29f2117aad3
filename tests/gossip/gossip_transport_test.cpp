// The gossip transport with real sockets on loopback. Waiting uses pump_until(): a generous safety limit,
// never a timing assertion. Times in the issue (30 s outage, converge within 1 s) are scaled down: resync_s =
// 0.2 s.
#include "kb/gossip_transport.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <sys/socket.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "gossip_fleet.h"
#include "gossip_test_util.h"

namespace flotilla::kb {
namespace {

using testing::Agent;
using testing::Fleet;
using testing::now_s;
using testing::pump_until;
using testing::TempDir;

void write_own(Agent& a, const std::string& id, int n, double v) {
  for (int i = 0; i < n; ++i) ASSERT_TRUE(a.kb->set("agent." + id + ".k" + std::to_string(i), v + i).ok());
}

// Tests that three unicast transports exchange their globals.
TEST(GossipTransportTest, UnicastThreeAgentsConverge) {
  Fleet f;
  for (const char* id : {"u1", "u2", "u3"}) f.add(f.config(id));
  f.mesh();
  for (int i = 0; i < 3; ++i) write_own(f.agents[i], "u" + std::to_string(i + 1), 5, i);
  EXPECT_TRUE(pump_until([&](double t) { f.tick(t); }, [&] { return f.agree("agent.", 15); }));
}

// Tests that a unicast port is exclusive: a second unicast agent on it is refused (it would take some of the
// first one's datagrams), while broadcast agents share theirs (the next test).
TEST(GossipTransportTest, UnicastPortIsExclusive) {
  Fleet f;
  Agent& first = f.add(f.config("x1"));
  TransportConfig c = f.config("x2");
  c.port = first.t->bound_port();
  KnowledgeBase kb(writer_id_for("x2"));
  std::unique_ptr<GossipTransport> second;
  Status s = GossipTransport::create(kb, c, second);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("Address already in use"), std::string::npos) << s.message();
}

// Tests that three broadcast transports on one port exchange globals and ignore their own datagrams.
TEST(GossipTransportTest, BroadcastThreeAgentsConverge) {
  Fleet f;
  Agent& first = f.add(f.config("b1", TransportMode::kBroadcast));
  for (const char* id : {"b2", "b3"}) {
    TransportConfig c = f.config(id, TransportMode::kBroadcast);
    c.port = first.t->bound_port();
    c.broadcast.port = first.t->bound_port();
    f.add(c);
  }
  for (int i = 0; i < 3; ++i) write_own(f.agents[i], "b" + std::to_string(i + 1), 5, i);
  EXPECT_TRUE(pump_until([&](double t) { f.tick(t); }, [&] { return f.agree("agent.", 15); }));
  EXPECT_GT(f.agents[0].t->counters().ignored_own, 0u);
}

// Tests that three multicast transports (interface 127.0.0.1, loopback on) exchange globals.
TEST(GossipTransportTest, MulticastThreeAgentsConverge) {
  {
    // qemu-user (the ARM test runs) does not translate IP_MULTICAST_IF; real ARM kernels do.
    KnowledgeBase probe(1);
    std::unique_ptr<GossipTransport> t;
    Fleet f;
    Status s = GossipTransport::create(probe, f.config("probe", TransportMode::kMulticast), t);
    if (!s.ok() && s.message().find("IP_MULTICAST_IF") != std::string::npos &&
        s.message().find("Protocol not available") != std::string::npos) {
      GTEST_SKIP() << "this kernel interface (qemu-user) lacks IP_MULTICAST_IF: " << s.message();
    }
  }
  Fleet f;
  Agent& first = f.add(f.config("m1", TransportMode::kMulticast));
  for (const char* id : {"m2", "m3"}) {
    TransportConfig c = f.config(id, TransportMode::kMulticast);
    c.port = first.t->bound_port();
    c.group.port = first.t->bound_port();
    f.add(c);
  }
  for (int i = 0; i < 3; ++i) write_own(f.agents[i], "m" + std::to_string(i + 1), 5, i);
  EXPECT_TRUE(pump_until([&](double t) { f.tick(t); }, [&] { return f.agree("agent.", 15); }));
  EXPECT_GT(f.agents[0].t->counters().ignored_own, 0u);
}

// Tests that transports without a receive thread converge when their owner calls receive_pending() each
// tick, fault-delayed datagrams included, and that nothing is applied between those calls.
TEST(GossipTransportTest, CallerThreadReceiveConvergesThroughReceivePending) {
  Fleet f;
  for (const char* id : {"c1", "c2", "c3"}) {
    TransportConfig c = f.config(id);
    c.receive_thread = false;
    c.delay_ms = 5;
    f.add(c);
  }
  f.mesh();
  for (int i = 0; i < 3; ++i) write_own(f.agents[i], "c" + std::to_string(i + 1), 5, i);
  f.tick(now_s());
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(f.agents[0].kb->records("agent.c2.").size(), 0u);  // waiting on the socket, not applied
  EXPECT_TRUE(pump_until(
      [&](double t) {
        for (Agent& a : f.agents) (void)a.t->receive_pending();
        f.tick(t);
      },
      [&] { return f.agree("agent.", 15); }));
  EXPECT_GT(f.agents[0].t->counters().datagrams_in, 0u);
}

// Tests that receive_pending() does nothing on a transport with its own receive thread, or after stop().
TEST(GossipTransportTest, ReceivePendingIsANoOpWithAReceiveThreadOrStopped) {
  Fleet f;
  Agent& threaded = f.add(f.config("t1"));
  TransportConfig c = f.config("t2");
  c.receive_thread = false;
  Agent& caller = f.add(c);
  f.mesh();
  write_own(threaded, "t1", 3, 1);
  f.tick(now_s());
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(threaded.t->receive_pending(), 0u);
  caller.t->stop();
  EXPECT_EQ(caller.t->receive_pending(), 0u);
  EXPECT_EQ(caller.kb->records("agent.t1.").size(), 0u);
}

// Tests that one send() reaches every peer with every datagram (one sendmmsg for all copies) and counts
// each copy once.
TEST(GossipTransportTest, BatchedSendCountsEveryCopy) {
  Fleet f;
  TransportConfig small = f.config("s0");
  small.max_datagram = 256;  // forces several datagrams
  f.add(small);
  for (const char* id : {"s1", "s2", "s3"}) f.add(f.config(id));
  f.mesh();
  write_own(f.agents[0], "s0", 60, 1);
  f.agents[0].t->send(now_s());
  const TransportCounters c = f.agents[0].t->counters();
  EXPECT_GT(c.datagrams_out, 3u);
  EXPECT_EQ(c.datagrams_out % 3, 0u);  // the same datagrams to each of the three peers
  EXPECT_EQ(c.send_errors, 0u);
  EXPECT_TRUE(pump_until([](double) {},
                         [&] {
                           for (size_t i = 1; i < 4; ++i) {
                             if (f.agents[i].kb->records("agent.s0.").size() != 60) return false;
                           }
                           return true;
                         }));
}

// Tests that three writers converge under 30% drop, 30% duplication and random delay (reordering), including
// writes to shared keys (the merge picks the same winner everywhere).
TEST(GossipTransportTest, ConvergesUnderDropDuplicationAndReordering) {
  Fleet f;
  for (int i = 0; i < 3; ++i) {
    TransportConfig c = f.config("f" + std::to_string(i));
    c.drop_rate = 0.3;
    c.duplicate_rate = 0.3;
    c.delay_ms = 20;
    c.fault_seed = 11 + static_cast<uint64_t>(i);
    f.add(c);
  }
  f.mesh();
  for (int round = 0; round < 5; ++round) {
    for (int i = 0; i < 3; ++i) {
      write_own(f.agents[i], "f" + std::to_string(i), 40, round * 100);
      ASSERT_TRUE(f.agents[i].kb->set("fleet.shared", int64_t{round * 10 + i}).ok());
    }
    f.tick(now_s());
  }
  EXPECT_TRUE(pump_until([&](double t) { f.tick(t); }, [&] { return f.agree("", 121); }));
  const TransportCounters c = f.agents[0].t->counters();
  EXPECT_GT(c.dropped_injected, 0u);
  EXPECT_GT(c.rejected_replay, 0u);  // injected duplicates are caught by the window
}

// Tests that a late joiner converges within one round trip: peers answer its resync request on their next
// send() (periodic resync is set far away so only the request can explain convergence).
TEST(GossipTransportTest, LateJoinerConvergesWithinOneRoundTrip) {
  Fleet f;
  f.add_meshed({"l1", "l2"}, /*resync_s=*/3600);
  write_own(f.agents[0], "l1", 20, 1);
  write_own(f.agents[1], "l2", 20, 2);
  ASSERT_TRUE(pump_until([&](double t) { f.tick(t); },
                         [&] {
                           return f.agents[0].kb->records("agent.").size() == 40 &&
                                  f.agents[1].kb->records("agent.").size() == 40;
                         }));

  TransportConfig c = f.config("l3");
  c.resync_s = 3600;
  f.add(c, /*start=*/false);
  f.mesh();
  // l1 and l2 ask each other for a resync on first contact: let those settle, then wait for requests beyond
  // them.
  (void)pump_until([&](double now) { f.tick(now); }, [] { return false; }, 0.3);
  const uint64_t before0 = f.agents[0].t->counters().resync_requests_received;
  const uint64_t before1 = f.agents[1].t->counters().resync_requests_received;
  ASSERT_TRUE(f.agents[2].t->start().ok());  // sends the resync request
  auto requested = [&] {
    return f.agents[0].t->counters().resync_requests_received > before0 &&
           f.agents[1].t->counters().resync_requests_received > before1;
  };
  ASSERT_TRUE(pump_until([](double) {}, requested));
  const double t = now_s() + 1.0;  // past kMinAnswerInterval_s since any earlier answer
  f.agents[0].t->send(t);
  f.agents[1].t->send(t);
  EXPECT_TRUE(pump_until([](double) {}, [&] { return f.agents[2].kb->records("agent.").size() == 40; }));
}

// Tests that an agent cut off (drop_rate = 1) converges after the cut ends, through the periodic resync.
// Scaled: a 1 s outage and resync_s = 0.2 s stand for the 30 s outage and 1 s convergence.
TEST(GossipTransportTest, CutOffAgentConvergesAfterTheCut) {
  Fleet f;
  for (const char* id : {"c1", "c2", "c3"}) f.add(f.config(id));
  f.mesh();
  ASSERT_TRUE(f.agents[2].t->set_faults(1.0, 0, 0).ok());
  const double cut_end = now_s() + 1.0;
  int round = 0;
  (void)pump_until(
      [&](double t) {
        write_own(f.agents[0], "c1", 10, ++round);
        write_own(f.agents[1], "c2", 10, round);
        f.tick(t);
      },
      [&] { return now_s() >= cut_end; });
  EXPECT_TRUE(f.agents[2].kb->records("agent.c1.").empty());
  EXPECT_GT(f.agents[2].t->counters().dropped_injected, 0u);
  ASSERT_TRUE(f.agents[2].t->set_faults(0, 0, 0).ok());
  const double healed = now_s();
  EXPECT_TRUE(pump_until([&](double t) { f.tick(t); }, [&] { return f.agree("agent.", 20); }));
  std::printf("cut-off agent converged %.3f s after the cut ended (resync_s 0.2)\n", now_s() - healed);
}

// Tests the outage case literally: an agent cut off for 30 s (drop_rate = 1) with the default 5 s
// resync period converges within 1 s after the cut ends, because hearing peers again after a silence makes it
// ask for a resync at once (one round trip) instead of waiting for the periodic one.
TEST(GossipTransportTest, ThirtySecondOutageConvergesWithinOneSecond) {
  Fleet f;
  f.add_meshed({"o1", "o2", "o3"}, /*resync_s=*/5.0);
  ASSERT_TRUE(f.agents[2].t->set_faults(1.0, 0, 0).ok());
  const double cut_end = now_s() + 31.3;  // about 30 s, and off the 5 s resync grid
  int round = 0;
  (void)pump_until(
      [&](double t) {
        write_own(f.agents[0], "o1", 10, ++round);
        write_own(f.agents[1], "o2", 10, round);
        f.tick(t);
      },
      [&] { return now_s() >= cut_end; }, 40.0, 0.05);
  const uint64_t requests_before = f.agents[2].t->counters().resync_requests_sent;
  ASSERT_TRUE(f.agents[2].t->set_faults(0, 0, 0).ok());
  const double healed = now_s();
  // After the cut the peers only publish a heartbeat (as real agents publish their location every tick); the
  // 20 agent.* keys written during the cut can only reach o3 through a resync.
  EXPECT_TRUE(pump_until(
      [&](double t) {
        ++round;
        ASSERT_TRUE(f.agents[0].kb->set("beat.o1", static_cast<int64_t>(round)).ok());
        ASSERT_TRUE(f.agents[1].kb->set("beat.o2", static_cast<int64_t>(round)).ok());
        f.tick(t);
      },
      [&] { return f.agree("agent.", 20); }, 10.0, 0.05));
  const double took_s = now_s() - healed;
  std::printf("agent cut off for 31 s converged %.3f s after the cut ended (resync_s 5)\n", took_s);
  EXPECT_LT(took_s, 1.0);
  // Hearing peers again after the silence makes o3 ask for a resync at its next send. A periodic resync of a
  // peer may land first and converge o3 before that send (seen under qemu), so give it that send.
  EXPECT_TRUE(pump_until([&](double t) { f.tick(t); },
                         [&] { return f.agents[2].t->counters().resync_requests_sent > requests_before; },
                         1.0, 0.05));
}

// Reads one datagram from `fd` (blocking up to a few seconds).
std::vector<uint8_t> receive_one(int fd) {
  timeval tv{5, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
  std::vector<uint8_t> buf(2048);
  ssize_t n = ::recv(fd, buf.data(), buf.size(), 0);
  buf.resize(n > 0 ? static_cast<size_t>(n) : 0);
  return buf;
}

// Tests that, with a key, a flipped bit, a replayed datagram and a foreign domain are each rejected and
// counted.
TEST(GossipTransportTest, KeyedRejectsFlippedBitReplayAndForeignDomain) {
  TempDir dir;
  const std::string key = dir.path() + "/fleet.key";
  testing::write_file(key, testing::test_key_bytes(), 0600);
  Fleet f;
  TransportConfig ca = f.config("k1");
  ca.key_file = key;
  TransportConfig cb = f.config("k2");
  cb.key_file = key;
  Agent& a = f.add(ca, /*start=*/false);
  Agent& b = f.add(cb);

  // A "wire tap": A sends to a plain socket, which then plays attacker towards B.
  int tap = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(tap, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  ::inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
  ASSERT_EQ(::bind(tap, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
  socklen_t len = sizeof(addr);
  ::getsockname(tap, reinterpret_cast<sockaddr*>(&addr), &len);
  ASSERT_TRUE(a.t->set_peers({{"127.0.0.1", ntohs(addr.sin_port)}}).ok());
  ASSERT_TRUE(a.kb->set("fleet.secret", 42.0).ok());
  a.t->send(now_s());
  std::vector<uint8_t> captured = receive_one(tap);
  ASSERT_FALSE(captured.empty());

  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(b.t->bound_port());
  ::inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
  auto inject = [&](const std::vector<uint8_t>& d) {
    ::sendto(tap, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof(to));
  };
  std::vector<uint8_t> flipped = captured;
  flipped[flipped.size() / 2] ^= 0x04;
  inject(flipped);
  ASSERT_TRUE(pump_until([](double) {}, [&] { return b.t->counters().rejected_bad_mac == 1; }));
  EXPECT_FALSE(b.kb->get("fleet.secret").has_value());
  inject(captured);
  ASSERT_TRUE(pump_until([](double) {}, [&] { return b.kb->get_double("fleet.secret") == 42.0; }));
  inject(captured);
  EXPECT_TRUE(pump_until([](double) {}, [&] { return b.t->counters().rejected_replay == 1; }));
  ::close(tap);

  TransportConfig cf = f.config("k3");
  cf.key_file = key;
  cf.domain = "otherfleet";
  cf.peers = {{"127.0.0.1", b.t->bound_port()}};
  Agent& foreign = f.add(cf, /*start=*/false);
  ASSERT_TRUE(foreign.kb->set("fleet.other", 1.0).ok());
  foreign.t->send(now_s());
  EXPECT_TRUE(pump_until([](double) {}, [&] { return b.t->counters().rejected_foreign_domain >= 1; }));
  EXPECT_FALSE(b.kb->get("fleet.other").has_value());
}

// Tests that, over a real socket, a valid datagram of max_datagram + 1 bytes (1201 with the default 1200) is
// counted as bad length and not applied, while one of exactly max_datagram is applied (issue 15, defect 14).
TEST(GossipTransportTest, RejectsADatagramOneByteOverMaxDatagram) {
  Fleet f;
  TransportConfig cb = f.config("len2");
  cb.warn_unauthenticated = false;
  Agent& b = f.add(cb);
  ASSERT_EQ(cb.max_datagram, 1200u);

  GossipHeader h;
  h.domain = cb.domain;
  h.sender = writer_id_for("len1");
  h.epoch = 1;
  auto of_size = [&](size_t bytes, const std::string& key, uint64_t seq) {
    auto pack = [&](size_t pad) {
      const std::vector<Record> records{Record{key, std::string(pad, 'p'), {seq, h.sender}}};
      return pack_datagrams(h, records, kMaxDatagramBytes, nullptr, seq).datagrams.at(0);
    };
    return pack(bytes - pack(0).size());
  };
  const std::vector<uint8_t> over = of_size(cb.max_datagram + 1, "fleet.over", 1);
  const std::vector<uint8_t> exact = of_size(cb.max_datagram, "fleet.exact", 2);
  ASSERT_EQ(over.size(), 1201u);
  ASSERT_EQ(exact.size(), 1200u);

  int tap = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(tap, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(b.t->bound_port());
  ::inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
  for (const std::vector<uint8_t>* d : {&over, &exact}) {
    ASSERT_EQ(::sendto(tap, d->data(), d->size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof(to)),
              static_cast<ssize_t>(d->size()));
  }
  ::close(tap);
  ASSERT_TRUE(pump_until([](double) {}, [&] { return b.kb->get("fleet.exact").has_value(); }));
  EXPECT_EQ(b.t->counters().rejected_bad_length, 1u);
  EXPECT_FALSE(b.kb->get("fleet.over").has_value());
}

// Tests that a key file with the wrong mode stops create() with a message naming the file and the mode.
TEST(GossipTransportTest, RefusesAKeyFileWithTheWrongMode) {
  TempDir dir;
  const std::string key = dir.path() + "/fleet.key";
  testing::write_file(key, testing::test_key_bytes(), 0644);
  KnowledgeBase kb(1);
  TransportConfig c = Fleet().config("bad");
  c.key_file = key;
  std::unique_ptr<GossipTransport> t;
  Status s = GossipTransport::create(kb, c, t);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("key_file " + key + ": mode 0644, must be 0600 or 0400"), std::string::npos)
      << s.message();
  EXPECT_EQ(t, nullptr);
}

// Tests that a key file of the wrong length stops create() with a message naming the length.
TEST(GossipTransportTest, RefusesAKeyFileWithTheWrongLength) {
  TempDir dir;
  const std::string key = dir.path() + "/fleet.key";
  testing::write_file(key, std::vector<uint8_t>(16, 1), 0600);
  KnowledgeBase kb(1);
  TransportConfig c = Fleet().config("bad");
  c.key_file = key;
  std::unique_ptr<GossipTransport> t;
  Status s = GossipTransport::create(kb, c, t);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("16 bytes, must be exactly 32"), std::string::npos) << s.message();
}

// Tests that the boot epoch persists in state_dir and grows across restarts of the transport.
TEST(GossipTransportTest, BootEpochGrowsAcrossRestarts) {
  TempDir dir;
  TransportConfig c = Fleet().config("e1");
  c.state_dir = dir.path();
  KnowledgeBase kb(writer_id_for("e1"));
  std::unique_ptr<GossipTransport> first, second;
  ASSERT_TRUE(GossipTransport::create(kb, c, first).ok());
  ASSERT_TRUE(GossipTransport::create(kb, c, second).ok());
  EXPECT_GT(second->boot_epoch(), first->boot_epoch());
}

}  // namespace
}  // namespace flotilla::kb
