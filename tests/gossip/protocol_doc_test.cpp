// Speaks docs/PROTOCOL.md from a tiny encoder written from the document alone (no production codec or wire
// code), and checks a real transport accepts the datagrams and applies the records.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <sodium.h>
#include <sys/socket.h>

#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "gossip_test_util.h"
#include "kb/gossip_transport.h"
#include "kb/transport_counters.h"

namespace flotilla::kb {
namespace {

using testing::TempDir;

// --- independent encoder, from docs/PROTOCOL.md ---
struct Bytes {
  std::vector<uint8_t> b;
  void le(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  void text(const std::string& s) { b.insert(b.end(), s.begin(), s.end()); }
};

uint64_t doc_sender_id(const std::string& agent) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : agent) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h == 0 ? 1 : h;
}

// One datagram holding a double record and a string record, per the tables in the document.
std::vector<uint8_t> doc_datagram(const std::string& agent, uint64_t epoch, uint64_t seq,
                                  const GossipKey* key) {
  const uint64_t sender = doc_sender_id(agent);
  Bytes d;
  d.text("FLGS");
  d.le(1, 1);                  // version
  d.le(key ? 0x01 : 0x00, 1);  // flags
  d.le(8, 1);
  d.text("flotilla");
  d.le(sender, 8);
  d.le(epoch, 8);
  d.le(seq, 8);
  d.le(2, 2);  // record count
  // record 1: "fleet.speed" double 2.5 at clock 3
  d.le(11, 1);
  d.text("fleet.speed");
  d.le(2, 1);
  d.le(3, 8);
  d.le(sender, 8);
  uint64_t bits;
  const double v = 2.5;
  std::memcpy(&bits, &v, 8);
  d.le(bits, 8);
  // record 2: "fleet.name" string "kayak" at clock 4
  d.le(10, 1);
  d.text("fleet.name");
  d.le(3, 1);
  d.le(4, 8);
  d.le(sender, 8);
  d.le(5, 4);
  d.text("kayak");
  if (key) {
    uint8_t mac[32];
    crypto_auth_hmacsha256(mac, d.b.data(), d.b.size(), key->data());
    d.b.insert(d.b.end(), mac, mac + 32);
  }
  return d.b;
}

void send_raw(uint16_t port, const std::vector<uint8_t>& d) {
  int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port);
  ::inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
  EXPECT_EQ(::sendto(fd, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof(to)),
            static_cast<ssize_t>(d.size()));
  ::close(fd);
}

void expect_applied(const std::string& key_file) {
  KnowledgeBase kb(writer_id_for("receiver"));
  TransportConfig c;
  c.agent_id = "receiver";
  c.bind_host = "127.0.0.1";
  c.port = 0;
  c.key_file = key_file;
  std::unique_ptr<GossipTransport> t;
  Status s = GossipTransport::create(kb, c, t);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_TRUE(t->start().ok());
  GossipKey key{};
  for (size_t i = 0; i < key.size(); ++i) key[i] = static_cast<uint8_t>(i);
  send_raw(t->bound_port(), doc_datagram("thirdparty", 77, 1, key_file.empty() ? nullptr : &key));
  ASSERT_TRUE(testing::pump_until([](double) {}, [&] { return t->counters().records_applied == 2; }));
  EXPECT_EQ(kb.get_double("fleet.speed"), 2.5);
  EXPECT_EQ(kb.get("fleet.name"), std::optional<Value>(std::string("kayak")));
  EXPECT_EQ(kb.get_record("fleet.speed")->version, (Version{3, doc_sender_id("thirdparty")}));
}

// Tests that an unauthenticated datagram assembled from the document is accepted and applied.
TEST(ProtocolDocTest, TransportAppliesAHandAssembledDatagram) {
  expect_applied("");
}

// Tests that a keyed datagram assembled from the document (HMAC-SHA256 over all bytes before it) is accepted.
TEST(ProtocolDocTest, TransportAppliesAHandAssembledKeyedDatagram) {
  TempDir dir;
  const std::string path = dir.path() + "/fleet.key";
  testing::write_file(path, testing::test_key_bytes(), 0600);
  expect_applied(path);
}

// Tests that a type 6 record (a tombstone: the fixed fields, no value) assembled from the document deletes
// the key the document's first datagram wrote, and leaves the other one (issue 15, defect 13).
TEST(ProtocolDocTest, TransportDeletesOnAHandAssembledTombstone) {
  KnowledgeBase kb(writer_id_for("receiver"));
  TransportConfig c;
  c.agent_id = "receiver";
  c.bind_host = "127.0.0.1";
  c.port = 0;
  c.warn_unauthenticated = false;
  std::unique_ptr<GossipTransport> t;
  ASSERT_TRUE(GossipTransport::create(kb, c, t).ok());
  ASSERT_TRUE(t->start().ok());
  send_raw(t->bound_port(), doc_datagram("thirdparty", 77, 1, nullptr));
  ASSERT_TRUE(testing::pump_until([](double) {}, [&] { return t->counters().records_applied == 2; }));
  const uint64_t sender = doc_sender_id("thirdparty");
  Bytes d;
  d.text("FLGS");
  d.le(1, 1);
  d.le(0, 1);
  d.le(8, 1);
  d.text("flotilla");
  d.le(sender, 8);
  d.le(77, 8);
  d.le(2, 8);  // sequence 2
  d.le(1, 2);  // one record
  d.le(11, 1);
  d.text("fleet.speed");
  d.le(6, 1);  // deleted
  d.le(5, 8);  // clock 5, after the write at 3
  d.le(sender, 8);
  ASSERT_EQ(d.b.size(), 41u + 19u + 10u);
  send_raw(t->bound_port(), d.b);
  ASSERT_TRUE(testing::pump_until([](double) {}, [&] { return t->counters().records_applied == 3; }));
  EXPECT_FALSE(kb.get("fleet.speed").has_value());
  EXPECT_EQ(kb.get("fleet.name"), std::optional<Value>(std::string("kayak")));
  EXPECT_EQ(t->counters().rejected_malformed, 0u);
}

// Tests that the document's sender id is the writer id the KB uses for the same agent id.
TEST(ProtocolDocTest, SenderIdMatchesWriterId) {
  EXPECT_EQ(doc_sender_id("boat1"), writer_id_for("boat1"));
  EXPECT_EQ(doc_sender_id(""), writer_id_for(""));
}

// Tests that the counter table names every TransportCounters field exactly once (the static_assert checks the
// count; this checks that no two entries share a name or a field).
TEST(ProtocolDocTest, CounterTableNamesEveryFieldOnce) {
  TransportCounters c;
  std::set<std::string_view> names;
  uint64_t n = 0;
  for (const TransportCounterField& f : kTransportCounterFields) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    c.*f.field = ++n;
  }
  n = 0;
  for (const TransportCounterField& f : kTransportCounterFields) EXPECT_EQ(c.*f.field, ++n) << f.name;
}

// Tests that docs/PROTOCOL.md's "Counters" table lists every transport counter (issue 15, defect 15).
TEST(ProtocolDocTest, DocumentsEveryCounter) {
  std::ifstream in(std::string(FLOTILLA_SOURCE_DIR) + "/docs/PROTOCOL.md");
  ASSERT_TRUE(in);
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string doc = buf.str();
  const size_t section = doc.find("\n## Counters\n");
  ASSERT_NE(section, std::string::npos);
  const std::string table = doc.substr(section, doc.find("\n## ", section + 1) - section);
  for (const TransportCounterField& f : kTransportCounterFields)
    EXPECT_NE(table.find("| `" + std::string(f.name) + "` |"), std::string::npos) << f.name;
}

}  // namespace
}  // namespace flotilla::kb
