#include "kb/gossip_receiver.h"

#include <gtest/gtest.h>

#include "kb/codec.h"

namespace flotilla::kb {
namespace {

constexpr WriterId kSelf = 100;
constexpr WriterId kPeer = 200;

GossipKey test_key() {
  GossipKey k{};
  for (size_t i = 0; i < k.size(); ++i) k[i] = static_cast<uint8_t>(i * 7);
  return k;
}

class GossipReceiverTest : public ::testing::TestWithParam<bool> {
 protected:
  GossipReceiverTest()
      : kb_(kSelf),
        receiver_(kb_, "flotilla", kSelf, keyed() ? std::optional(test_key()) : std::nullopt, c_) {}
  bool keyed() const { return GetParam(); }

  std::vector<uint8_t> datagram(std::vector<Record> records, uint64_t seq, uint64_t epoch = 1,
                                std::string_view domain = "flotilla", WriterId sender = kPeer) {
    GossipHeader h;
    h.domain = domain;
    h.sender = sender;
    h.epoch = epoch;
    GossipKey key = test_key();
    PackedDatagrams p = pack_datagrams(h, records, 1200, keyed() ? &key : nullptr, seq);
    return p.datagrams.at(0);
  }
  std::vector<uint8_t> one(uint64_t seq, double v = 1.5) {
    return datagram({Record{"fleet.x", v, {seq, kPeer}}}, seq);
  }

  KnowledgeBase kb_;
  AtomicTransportCounters c_;
  GossipReceiver receiver_;
};

// Tests that a valid datagram's records are merged into the KB and counted as applied.
TEST_P(GossipReceiverTest, AppliesAValidDatagram) {
  EXPECT_EQ(receiver_.handle_datagram(one(1)), DatagramVerdict::kAccepted);
  EXPECT_EQ(kb_.get_double("fleet.x"), 1.5);
  EXPECT_EQ(c_.records_applied.load(), 1u);
}

// Tests that a replayed datagram is rejected and counted, and a stale record is counted as stale.
TEST_P(GossipReceiverTest, RejectsAReplayedDatagram) {
  std::vector<uint8_t> d = one(1);
  EXPECT_EQ(receiver_.handle_datagram(d), DatagramVerdict::kAccepted);
  EXPECT_EQ(receiver_.handle_datagram(d), DatagramVerdict::kReplay);
  EXPECT_EQ(c_.rejected_replay.load(), 1u);
  // Same record again in a fresh datagram: accepted but stale.
  EXPECT_EQ(receiver_.handle_datagram(datagram({Record{"fleet.x", 1.5, {1, kPeer}}}, 2)),
            DatagramVerdict::kAccepted);
  EXPECT_EQ(c_.records_stale.load(), 1u);
}

// Tests that datagrams from a lower boot epoch are rejected after a higher one was seen.
TEST_P(GossipReceiverTest, RejectsALowerEpoch) {
  EXPECT_EQ(receiver_.handle_datagram(datagram({Record{"fleet.a", 1.0, {1, kPeer}}}, 1, /*epoch=*/9)),
            DatagramVerdict::kAccepted);
  EXPECT_EQ(receiver_.handle_datagram(datagram({Record{"fleet.b", 1.0, {2, kPeer}}}, 5, /*epoch=*/8)),
            DatagramVerdict::kReplay);
  EXPECT_FALSE(kb_.get("fleet.b").has_value());
}

// Tests that another fleet's domain is ignored and counted.
TEST_P(GossipReceiverTest, IgnoresAForeignDomain) {
  EXPECT_EQ(receiver_.handle_datagram(datagram({Record{"fleet.x", 1.0, {1, kPeer}}}, 1, 1, "otherfleet")),
            DatagramVerdict::kForeignDomain);
  EXPECT_EQ(c_.rejected_foreign_domain.load(), 1u);
  EXPECT_FALSE(kb_.get("fleet.x").has_value());
}

// Tests that our own looped-back datagrams are ignored.
TEST_P(GossipReceiverTest, IgnoresItsOwnDatagrams) {
  EXPECT_EQ(
      receiver_.handle_datagram(datagram({Record{"fleet.x", 1.0, {1, kSelf}}}, 1, 1, "flotilla", kSelf)),
      DatagramVerdict::kOwn);
  EXPECT_FALSE(kb_.get("fleet.x").has_value());
}

// Tests that a verified datagram with our sender id from another boot epoch (a second daemon with our
// agent.id) is ignored, counted each time and reported once, while our own epoch is still just our own
// (issue 15, defect 18).
TEST_P(GossipReceiverTest, ReportsADuplicateAgentIdOnce) {
  std::vector<uint64_t> reported;
  receiver_.set_own_epoch(5, [&](uint64_t other) { reported.push_back(other); });
  auto as_self = [&](uint64_t epoch, uint64_t seq) {
    return receiver_.handle_datagram(
        datagram({Record{"fleet.twin", 1.0, {seq, kSelf}}}, seq, epoch, "flotilla", kSelf));
  };
  EXPECT_EQ(as_self(/*epoch=*/7, 1), DatagramVerdict::kDuplicateId);
  EXPECT_EQ(as_self(/*epoch=*/7, 2), DatagramVerdict::kDuplicateId);
  EXPECT_EQ(as_self(/*epoch=*/3, 1), DatagramVerdict::kDuplicateId);
  EXPECT_EQ(as_self(/*epoch=*/5, 1), DatagramVerdict::kOwn);
  EXPECT_EQ(reported, std::vector<uint64_t>{7});
  EXPECT_EQ(c_.rejected_duplicate_id.load(), 3u);
  EXPECT_EQ(c_.ignored_own.load(), 1u);
  EXPECT_FALSE(kb_.get("fleet.twin").has_value());
}

// Tests that a datagram whose sender id is 0 (no agent has it) is malformed: nothing applied, no replay
// window created (issue 15, defect 17).
TEST_P(GossipReceiverTest, RejectsSenderIdZero) {
  EXPECT_EQ(receiver_.handle_datagram(datagram({Record{"fleet.zero", 1.0, {1, kPeer}}}, 1, 1, "flotilla", 0)),
            DatagramVerdict::kMalformed);
  EXPECT_EQ(c_.rejected_malformed.load(), 1u);
  EXPECT_FALSE(kb_.get("fleet.zero").has_value());
  EXPECT_EQ(receiver_.sender_count(), 0u);
}

// Tests that flipping any single bit of a keyed datagram is caught (counted, KB unchanged).
TEST_P(GossipReceiverTest, FlippedBitIsRejected) {
  if (!keyed()) GTEST_SKIP() << "without a key a flipped value bit is undetectable by design";
  const std::vector<uint8_t> good = one(1, 2.5);
  for (size_t bit = 0; bit < good.size() * 8; ++bit) {
    std::vector<uint8_t> d = good;
    d[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    EXPECT_NE(receiver_.handle_datagram(d), DatagramVerdict::kAccepted) << "bit " << bit;
  }
  EXPECT_FALSE(kb_.get("fleet.x").has_value());
  EXPECT_GT(c_.rejected_bad_mac.load(), good.size() * 8 / 2);
  EXPECT_EQ(receiver_.handle_datagram(good), DatagramVerdict::kAccepted);
}

// Tests that truncating a datagram at every length is rejected without changing the KB.
TEST_P(GossipReceiverTest, RejectsEveryTruncation) {
  const std::vector<uint8_t> good = one(1);
  for (size_t n = 0; n < good.size(); ++n) {
    EXPECT_NE(receiver_.handle_datagram(std::span(good).first(n)), DatagramVerdict::kAccepted) << n;
  }
  EXPECT_FALSE(kb_.get("fleet.x").has_value());
  EXPECT_EQ(receiver_.handle_datagram(good), DatagramVerdict::kAccepted);  // nothing moved the window
}

// A valid datagram from kPeer of exactly `bytes` bytes (one string record, padded to fit).
std::vector<uint8_t> datagram_of_size(size_t bytes, uint64_t seq, bool keyed) {
  GossipHeader h;
  h.domain = "flotilla";
  h.sender = kPeer;
  h.epoch = 1;
  GossipKey key = test_key();
  auto pack = [&](size_t pad) {
    const std::vector<Record> records{Record{"fleet.s", std::string(pad, 'p'), {seq, kPeer}}};
    return pack_datagrams(h, records, kMaxDatagramBytes, keyed ? &key : nullptr, seq).datagrams.at(0);
  };
  const size_t base = pack(0).size();
  return pack(bytes - base);  // a string's bytes add one for one (its length field is fixed-width)
}

// Tests that a datagram one byte longer than the receiver's max_datagram is rejected as bad length (and one
// of exactly max_datagram is accepted), at both the smallest limit and the default (issue 15, defect 14).
TEST_P(GossipReceiverTest, RejectsADatagramOneByteOverMaxDatagram) {
  for (const size_t limit : {kMinDatagramBytes, size_t{1200}}) {
    KnowledgeBase kb(kSelf);
    AtomicTransportCounters c;
    GossipReceiver receiver(kb, "flotilla", kSelf, keyed() ? std::optional(test_key()) : std::nullopt, c,
                            limit);
    const std::vector<uint8_t> over = datagram_of_size(limit + 1, 1, keyed());
    ASSERT_EQ(over.size(), limit + 1);
    EXPECT_EQ(receiver.handle_datagram(over), DatagramVerdict::kBadLength) << limit;
    EXPECT_EQ(c.rejected_bad_length.load(), 1u);
    EXPECT_FALSE(kb.get("fleet.s").has_value());
    const std::vector<uint8_t> exact = datagram_of_size(limit, 2, keyed());
    ASSERT_EQ(exact.size(), limit);
    EXPECT_EQ(receiver.handle_datagram(exact), DatagramVerdict::kAccepted) << limit;
    EXPECT_TRUE(kb.get("fleet.s").has_value());
  }
}

// Tests that one record with clock 2^64 - 1 is refused and counted while the rest of its datagram applies,
// and that the KB's Lamport clock neither jumps nor wraps (issue 15, defect 16).
TEST_P(GossipReceiverTest, RefusesARecordWithAClockFarAhead) {
  EXPECT_EQ(receiver_.handle_datagram(datagram(
                {Record{"fleet.forged", 1.0, {UINT64_MAX, kPeer}}, Record{"fleet.x", 2.0, {5, kPeer}}}, 1)),
            DatagramVerdict::kAccepted);
  EXPECT_FALSE(kb_.get("fleet.forged").has_value());
  EXPECT_EQ(kb_.get_double("fleet.x"), 2.0);
  EXPECT_EQ(c_.records_clock_ahead.load(), 1u);
  EXPECT_EQ(c_.records_applied.load(), 1u);
  EXPECT_EQ(kb_.clock(), 5u);
  ASSERT_TRUE(kb_.set("fleet.mine", 1.0).ok());
  EXPECT_EQ(kb_.get_record("fleet.mine")->version.clock, 6u);
}

// Tests the bound's edge: a clock exactly max_clock_ahead past ours is accepted, one more is refused, and the
// bound is taken before the datagram's records move the clock.
TEST_P(GossipReceiverTest, MaxClockAheadIsInclusive) {
  KnowledgeBase kb(kSelf);
  AtomicTransportCounters c;
  GossipReceiver receiver(kb, "flotilla", kSelf, keyed() ? std::optional(test_key()) : std::nullopt, c,
                          kMaxDatagramBytes, /*max_clock_ahead=*/1000);
  ASSERT_TRUE(kb.set("fleet.mine", 1.0).ok());
  ASSERT_EQ(kb.clock(), 1u);
  EXPECT_EQ(receiver.handle_datagram(datagram(
                {Record{"fleet.edge", 1.0, {1001, kPeer}}, Record{"fleet.far", 1.0, {1002, kPeer}}}, 1)),
            DatagramVerdict::kAccepted);
  EXPECT_TRUE(kb.get("fleet.edge").has_value());
  EXPECT_FALSE(kb.get("fleet.far").has_value());
  EXPECT_EQ(c.records_clock_ahead.load(), 1u);
  EXPECT_EQ(kb.clock(), 1001u);
}

// Tests that a keyed receiver rejects unkeyed datagrams and an unkeyed receiver rejects keyed ones.
TEST_P(GossipReceiverTest, RejectsAMismatchedAuthenticationFlag) {
  std::vector<uint8_t> d = one(1);
  if (keyed()) {
    d.resize(d.size() - kMacBytes);
    d[5] &= static_cast<uint8_t>(~kFlagAuthenticated);
  } else {
    d[5] |= kFlagAuthenticated;
    d.resize(d.size() + kMacBytes, 0);
  }
  EXPECT_EQ(receiver_.handle_datagram(d), DatagramVerdict::kBadMac);
  EXPECT_EQ(c_.rejected_bad_mac.load(), 1u);
}

// Tests that an absurd record count is malformed, changes nothing, and does not move the replay window.
TEST_P(GossipReceiverTest, RejectsAnAbsurdRecordCount) {
  GossipHeader h;
  h.domain = "flotilla";
  h.sender = kPeer;
  h.epoch = 1;
  h.sequence = 1;
  h.record_count = 65535;
  std::vector<uint8_t> d;
  encode_header(h, d);
  std::vector<uint8_t> rec = encode_records(std::vector<Record>{Record{"fleet.x", 1.0, {1, kPeer}}});
  d.insert(d.end(), rec.begin(), rec.end());
  if (keyed()) {
    d[5] |= kFlagAuthenticated;
    append_mac(d, test_key());
  }
  EXPECT_EQ(receiver_.handle_datagram(d), DatagramVerdict::kMalformed);
  EXPECT_FALSE(kb_.get("fleet.x").has_value());
  EXPECT_EQ(receiver_.handle_datagram(one(1)), DatagramVerdict::kAccepted);
}

// Tests that a local ('.') key from the network is malformed and not applied.
TEST_P(GossipReceiverTest, RejectsLocalKeys) {
  EXPECT_EQ(receiver_.handle_datagram(datagram({Record{".secret", 1.0, {1, kPeer}}}, 1)),
            DatagramVerdict::kMalformed);
  EXPECT_FALSE(kb_.get(".secret").has_value());
}

// Tests that a resync request is reported once.
TEST_P(GossipReceiverTest, ReportsAResyncRequestOnce) {
  GossipHeader h;
  h.flags = kFlagResyncRequest;
  h.domain = "flotilla";
  h.sender = kPeer;
  h.epoch = 1;
  uint64_t seq = 1;
  GossipKey key = test_key();
  PackedDatagrams p = pack_datagrams(h, {}, 1200, keyed() ? &key : nullptr, seq);
  EXPECT_EQ(receiver_.handle_datagram(p.datagrams.at(0)), DatagramVerdict::kAccepted);
  EXPECT_TRUE(receiver_.take_resync_request());
  EXPECT_FALSE(receiver_.take_resync_request());
}

INSTANTIATE_TEST_SUITE_P(KeyedAndUnkeyed, GossipReceiverTest, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& p) {
                           return p.param ? "Keyed" : "Unkeyed";
                         });

}  // namespace
}  // namespace flotilla::kb
