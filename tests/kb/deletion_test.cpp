// Deletion as a tombstone (issue 15, defect 13): a deletion is a versioned write that merges by the usual
// rule; readers see the key as absent; a later write of any type revives it.
#include <gtest/gtest.h>

#include "kb/knowledge_base.h"

namespace flotilla::kb {
namespace {

constexpr WriterId kSelf = 7;

// Tests that a deleted key reads as absent through every getter, by name and by handle, and that the handle
// stays valid (the slot is kept).
TEST(KbDeletion, DeletedKeyReadsAsAbsentAndTheHandleStays) {
  KnowledgeBase kb(kSelf);
  const KnowledgeBase::Handle h = kb.handle("fleet.speed");
  kb.set(h, 2.5);
  const KnowledgeBase::Handle s = kb.handle("fleet.name");
  kb.set(s, Value(std::string("kayak")));
  ASSERT_TRUE(kb.erase("fleet.speed").ok());
  kb.erase(s);
  for (const char* key : {"fleet.speed", "fleet.name"}) {
    EXPECT_FALSE(kb.get(key).has_value()) << key;
    EXPECT_FALSE(kb.get_double(key).has_value()) << key;
    EXPECT_FALSE(kb.get_int(key).has_value()) << key;
    EXPECT_FALSE(kb.get_record(key).has_value()) << key;
  }
  EXPECT_FALSE(kb.get(h).has_value());
  EXPECT_FALSE(kb.get_double(h).has_value());
  EXPECT_FALSE(kb.get(s).has_value());
  EXPECT_EQ(h.key(), "fleet.speed");
  EXPECT_TRUE(kb.records().empty());
  EXPECT_EQ(kb.size(), 2u);  // the index entries stay
  kb.set(h, 3.5);
  EXPECT_EQ(kb.get_double(h), 3.5);
}

// Tests that a write after a deletion may give the key another type (the point: fixing a mistyped key), and
// that its version is newer than the tombstone's.
TEST(KbDeletion, WriteAfterDeleteRevivesWithAnyType) {
  KnowledgeBase kb(kSelf);
  ASSERT_TRUE(kb.set("fleet.speed", std::string("fast")).ok());
  ASSERT_TRUE(kb.erase("fleet.speed").ok());
  const uint64_t deleted_at = kb.all_records().at(0).version.clock;
  ASSERT_TRUE(kb.set("fleet.speed", 2.5).ok());
  EXPECT_EQ(kb.get_double("fleet.speed"), 2.5);
  EXPECT_GT(kb.get_record("fleet.speed")->version.clock, deleted_at);
}

// Tests that a deletion wins or loses by version like any write: a stale remote value cannot revive the key,
// a remote tombstone older than the held value is stale, and a newer remote value revives it.
TEST(KbDeletion, TombstonesMergeByVersion) {
  KnowledgeBase kb(kSelf);
  EXPECT_EQ(kb.apply_remote(Record{"k", int64_t{1}, {10, 5}}), ApplyResult::kApplied);
  EXPECT_EQ(kb.apply_remote(Record{"k", Deleted{}, {11, 5}}), ApplyResult::kApplied);
  EXPECT_FALSE(kb.get("k").has_value());
  EXPECT_EQ(kb.apply_remote(Record{"k", int64_t{1}, {10, 5}}), ApplyResult::kStale);  // a late re-send
  EXPECT_EQ(kb.apply_remote(Record{"k", int64_t{2}, {11, 4}}), ApplyResult::kStale);  // tie, smaller writer
  EXPECT_FALSE(kb.get("k").has_value());
  EXPECT_EQ(kb.apply_remote(Record{"k", std::string("back"), {12, 1}}), ApplyResult::kApplied);
  EXPECT_EQ(kb.get("k"), std::optional<Value>(std::string("back")));
  EXPECT_EQ(kb.apply_remote(Record{"k", Deleted{}, {11, 9}}), ApplyResult::kStale);
  EXPECT_TRUE(kb.get("k").has_value());
}

// Tests that a deletion of a global key is collected as a delta and re-sent for anti-entropy by its writer
// (records_written_by), like that writer's other globals; records() leaves it out, all_records() keeps it.
TEST(KbDeletion, TombstoneIsADeltaAndInTheWritersResync) {
  KnowledgeBase kb(kSelf);
  ASSERT_TRUE(kb.set("fleet.a", int64_t{1}).ok());
  ASSERT_TRUE(kb.set("fleet.b", int64_t{2}).ok());
  (void)kb.collect_deltas();
  ASSERT_TRUE(kb.erase("fleet.a").ok());
  const std::vector<Record> deltas = kb.collect_deltas();
  ASSERT_EQ(deltas.size(), 1u);
  EXPECT_EQ(deltas[0].key, "fleet.a");
  EXPECT_TRUE(is_deleted(deltas[0].value));
  EXPECT_EQ(deltas[0].version.writer, kSelf);
  const std::vector<Record> mine = kb.records_written_by(kSelf);
  ASSERT_EQ(mine.size(), 2u);
  EXPECT_TRUE(is_deleted(mine[0].value));
  EXPECT_EQ(kb.records().size(), 1u);
  EXPECT_EQ(kb.all_records().size(), 2u);
}

// Tests that a local ('.') key can be deleted locally, is never collected, and that a remote tombstone may
// not delete a local key.
TEST(KbDeletion, LocalKeysDeleteLocallyAndNeverTravel) {
  KnowledgeBase kb(kSelf);
  ASSERT_TRUE(kb.set(".scratch", int64_t{1}).ok());
  (void)kb.collect_deltas();
  ASSERT_TRUE(kb.erase(".scratch").ok());
  EXPECT_FALSE(kb.get(".scratch").has_value());
  EXPECT_TRUE(kb.collect_deltas().empty());
  EXPECT_TRUE(kb.records_written_by(kSelf).empty());
  ASSERT_TRUE(kb.set(".kept", int64_t{2}).ok());
  EXPECT_EQ(kb.apply_remote(Record{".kept", Deleted{}, {1000, 99}}), ApplyResult::kRejected);
  EXPECT_EQ(kb.get_int(".kept"), 2);
}

// Tests that deleting a key never written still writes a tombstone (a replica may delete what it has not
// heard of yet, and the fleet merges it), and that an invalid key is refused.
TEST(KbDeletion, DeletingAnUnknownKeyWritesATombstone) {
  KnowledgeBase kb(kSelf);
  ASSERT_TRUE(kb.erase("fleet.never").ok());
  EXPECT_FALSE(kb.get("fleet.never").has_value());
  EXPECT_EQ(kb.collect_deltas().size(), 1u);
  EXPECT_FALSE(kb.erase("bad key").ok());
}

}  // namespace
}  // namespace flotilla::kb
