#include "kb/lockstep_inbox.h"

#include <gtest/gtest.h>

#include "kb/gossip_wire.h"

namespace flotilla::kb {
namespace {

constexpr WriterId kA = 300;
constexpr WriterId kB = 200;

// One datagram of `sender` with sequence `seq` (one record, so the bytes differ per datagram).
std::vector<uint8_t> datagram(WriterId sender, uint64_t seq, std::string_view domain = "flotilla") {
  GossipHeader h;
  h.domain = domain;
  h.sender = sender;
  h.epoch = 1;
  const Record r{"fleet.x", static_cast<double>(seq), {seq, sender}};
  uint64_t next = seq;
  return pack_datagrams(h, std::span<const Record>(&r, 1), 1200, nullptr, next).datagrams.at(0);
}

// (sender, sequence) of each released datagram, in release order.
std::vector<std::pair<WriterId, uint64_t>> release(LockstepInbox& inbox, std::vector<DeliveryLimit> limits) {
  std::vector<std::pair<WriterId, uint64_t>> out;
  inbox.release(limits, [&](std::span<const uint8_t> d) {
    GossipHeader h;
    size_t n = 0;
    EXPECT_EQ(parse_header(d, h, n), WireError::kNone);
    out.emplace_back(h.sender, h.sequence);
  });
  return out;
}

// Tests that datagrams are released in (sender, sequence) order whatever order they arrived in.
TEST(LockstepInbox, ReleasesInCanonicalOrder) {
  LockstepInbox one, two;
  for (auto [s, q] : std::vector<std::pair<WriterId, uint64_t>>{{kA, 2}, {kB, 1}, {kA, 1}, {kB, 2}})
    ASSERT_TRUE(one.hold(datagram(s, q)));
  for (auto [s, q] : std::vector<std::pair<WriterId, uint64_t>>{{kB, 2}, {kA, 1}, {kB, 1}, {kA, 2}})
    ASSERT_TRUE(two.hold(datagram(s, q)));
  const std::vector<std::pair<WriterId, uint64_t>> expected = {{kB, 1}, {kB, 2}, {kA, 1}, {kA, 2}};
  EXPECT_EQ(release(one, {}), expected);
  EXPECT_EQ(release(two, {}), expected);
  EXPECT_EQ(one.held(), 0u);
}

// Tests that a datagram past its sender's limit (sent in a later tick) stays held until a later limit.
TEST(LockstepInbox, HoldsWhatASenderSentAfterItsLimit) {
  LockstepInbox inbox;
  for (uint64_t q = 1; q <= 3; ++q) ASSERT_TRUE(inbox.hold(datagram(kA, q)));
  ASSERT_TRUE(inbox.hold(datagram(kB, 1)));
  const std::vector<std::pair<WriterId, uint64_t>> first = {{kB, 1}, {kA, 1}, {kA, 2}};
  EXPECT_EQ(release(inbox, {{kA, 2}, {kB, 1}}), first);
  EXPECT_EQ(inbox.held(), 1u);
  const std::vector<std::pair<WriterId, uint64_t>> second = {{kA, 3}};
  EXPECT_EQ(release(inbox, {{kA, 3}, {kB, 1}}), second);
}

// Tests that completeness needs every sequence up to the limit, including one that arrives out of order.
TEST(LockstepInbox, CompleteOnlyWhenEverySequenceUpToTheLimitArrived) {
  LockstepInbox inbox;
  const std::vector<DeliveryLimit> limits = {{kA, 3}};
  EXPECT_FALSE(inbox.complete(limits));
  ASSERT_TRUE(inbox.hold(datagram(kA, 1)));
  ASSERT_TRUE(inbox.hold(datagram(kA, 3)));
  EXPECT_FALSE(inbox.complete(limits));
  EXPECT_EQ(inbox.first_missing(limits), (DeliveryLimit{kA, 1}));
  ASSERT_TRUE(inbox.hold(datagram(kA, 2)));
  EXPECT_TRUE(inbox.complete(limits));
  EXPECT_TRUE(inbox.complete(std::vector<DeliveryLimit>{{kB, 0}}));  // nothing sent yet: nothing to wait for
  (void)release(inbox, limits);
  EXPECT_TRUE(inbox.complete(limits));  // released datagrams still count as arrived
}

// Tests that a datagram whose header does not parse is refused (the caller counts it at once).
TEST(LockstepInbox, RefusesAnUnparseableDatagram) {
  LockstepInbox inbox;
  const std::vector<uint8_t> junk = {'F', 'L', 'G', 'S', 9};
  EXPECT_FALSE(inbox.hold(junk));
  EXPECT_EQ(inbox.held(), 0u);
}

// Tests that an inbox of one fleet refuses another fleet's datagram (a reused port, a shared group), so it
// neither counts as the arrival of that sender's sequence nor is released as this fleet's.
TEST(LockstepInbox, RefusesAnotherDomainsDatagram) {
  LockstepInbox inbox("fleet-a");
  EXPECT_FALSE(inbox.hold(datagram(kA, 1, "fleet-b")));
  EXPECT_EQ(inbox.held(), 0u);
  EXPECT_FALSE(inbox.complete(std::vector<DeliveryLimit>{{kA, 1}}));
  EXPECT_TRUE(inbox.hold(datagram(kA, 1, "fleet-a")));
  EXPECT_TRUE(inbox.complete(std::vector<DeliveryLimit>{{kA, 1}}));
}

}  // namespace
}  // namespace flotilla::kb
