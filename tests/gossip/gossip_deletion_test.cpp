// Deletions over real gossip on loopback (issue 15, defect 13): a tombstone travels as a delta, and a peer
// that missed it learns it from the deleting agent's anti-entropy re-sends, while its own stale copy loses.
#include <gtest/gtest.h>

#include "gossip_fleet.h"
#include "gossip_test_util.h"

namespace flotilla::kb {
namespace {

using testing::Fleet;
using testing::pump_until;

// Tests that a deletion reaches a peer as a delta (periodic resync far away), and that a later write of
// another type revives the key there too.
TEST(GossipDeletion, ReachesAPeerAsADelta) {
  Fleet f;
  f.add_meshed({"d1", "d2"}, /*resync_s=*/3600);
  KnowledgeBase& a = *f.agents[0].kb;
  KnowledgeBase& b = *f.agents[1].kb;
  auto tick = [&](double t) { f.tick(t); };
  ASSERT_TRUE(a.set("fleet.speed", std::string("fast")).ok());
  ASSERT_TRUE(pump_until(tick, [&] { return b.get("fleet.speed").has_value(); }));
  ASSERT_TRUE(a.erase("fleet.speed").ok());
  EXPECT_TRUE(pump_until(tick, [&] { return !b.get("fleet.speed").has_value(); }));
  ASSERT_EQ(b.all_records().size(), 1u);
  EXPECT_TRUE(is_deleted(b.all_records()[0].value));
  EXPECT_EQ(b.all_records()[0].version.writer, writer_id_for("d1"));
  ASSERT_TRUE(a.set("fleet.speed", 2.5).ok());
  EXPECT_TRUE(pump_until(tick, [&] { return b.get_double("fleet.speed") == 2.5; }));
}

// Tests that a peer cut off while another agent deletes the key it wrote keeps re-sending its old value,
// which loses at the deleting agent (the key stays deleted there), and that once the cut ends it learns the
// deletion from the deleting agent's anti-entropy (the delta was lost in the cut) and stops re-sending it.
TEST(GossipDeletion, PeerOfflineDuringTheDeleteLearnsItByAntiEntropy) {
  Fleet f;
  for (const char* id : {"e1", "e2"}) f.add(f.config(id));
  f.mesh();
  KnowledgeBase& a = *f.agents[0].kb;
  KnowledgeBase& b = *f.agents[1].kb;
  auto tick = [&](double t) { f.tick(t); };
  ASSERT_TRUE(b.set("fleet.mistyped", std::string("oops")).ok());
  ASSERT_TRUE(pump_until(tick, [&] { return a.get("fleet.mistyped").has_value(); }));

  ASSERT_TRUE(f.agents[1].t->set_faults(1.0, 0, 0).ok());  // b hears nothing
  ASSERT_TRUE(a.erase("fleet.mistyped").ok());
  const uint64_t stale_before = f.agents[0].t->counters().records_stale;
  const uint64_t resyncs_before = f.agents[1].t->counters().resyncs_sent;
  // b's periodic resyncs (resync_s 0.2) re-send the old value; each must lose at a.
  (void)pump_until(
      [&](double t) {
        f.tick(t);
        ASSERT_FALSE(a.get("fleet.mistyped").has_value());
      },
      [&] { return f.agents[1].t->counters().resyncs_sent >= resyncs_before + 3; });
  EXPECT_GT(f.agents[0].t->counters().records_stale, stale_before);
  EXPECT_FALSE(a.get("fleet.mistyped").has_value());
  EXPECT_EQ(b.get("fleet.mistyped"), std::optional<Value>(std::string("oops")));
  EXPECT_GT(f.agents[1].t->counters().dropped_injected, 0u);

  ASSERT_TRUE(f.agents[1].t->set_faults(0, 0, 0).ok());
  EXPECT_TRUE(pump_until(tick, [&] { return !b.get("fleet.mistyped").has_value(); }));
  EXPECT_TRUE(b.records_written_by(writer_id_for("e2")).empty());  // b no longer re-sends the old value
  EXPECT_EQ(a.all_records(), b.all_records());
}

}  // namespace
}  // namespace flotilla::kb
