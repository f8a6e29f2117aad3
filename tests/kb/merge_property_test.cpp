// Property test of the merge rule: whatever order replicas receive each other's writes in (with
// duplicates), they all end with the same value and version for every key.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "kb/knowledge_base.h"

namespace flotilla::kb {
namespace {

using InFlight = std::vector<std::pair<size_t, Record>>;  // (origin replica, record)

// Final delivery: each replica gets every other replica's records in its own random order, some twice.
void deliver_all(const std::vector<std::unique_ptr<KnowledgeBase>>& replicas, const InFlight& in_flight,
                 std::mt19937_64& rng) {
  for (size_t to = 0; to < replicas.size(); ++to) {
    InFlight order = in_flight;
    for (size_t i = 0; i < in_flight.size() / 4; ++i) order.push_back(in_flight[rng() % in_flight.size()]);
    std::shuffle(order.begin(), order.end(), rng);
    for (const auto& [from, rec] : order) {
      if (from != to) (void)replicas[to]->apply_remote(rec);
    }
  }
}

// Tests that three writers with random interleavings, duplicates and reordering converge to equal replicas.
TEST(MergeProperty, ThreeWritersConvergeUnderAnyArrivalOrder) {
  constexpr int kTrials = 300;
  const std::vector<std::string> keys = {"a", "b", "c", "d"};
  for (int trial = 0; trial < kTrials; ++trial) {
    std::mt19937_64 rng(static_cast<uint64_t>(trial));
    std::vector<std::unique_ptr<KnowledgeBase>> replicas;
    for (WriterId w = 1; w <= 3; ++w) replicas.push_back(std::make_unique<KnowledgeBase>(w));

    // Each replica writes random keys, sometimes after having received some of the others' records
    // (so clocks collide and ties on clock are common); every produced record is "in flight".
    std::vector<std::pair<size_t, Record>> in_flight;  // (origin replica, record)
    for (int step = 0; step < 40; ++step) {
      size_t who = rng() % 3;
      if (!in_flight.empty() && rng() % 3 == 0) {  // deliver something early
        const auto& [from, rec] = in_flight[rng() % in_flight.size()];
        if (from != who) (void)replicas[who]->apply_remote(rec);
      }
      const std::string& key = keys[rng() % keys.size()];
      ASSERT_TRUE(replicas[who]->set(key, static_cast<int64_t>(rng() % 1000)).ok());
      for (Record& r : replicas[who]->collect_deltas()) in_flight.emplace_back(who, std::move(r));
    }
    deliver_all(replicas, in_flight, rng);
    for (const std::string& key : keys) {
      auto r0 = replicas[0]->get_record(key);
      for (size_t i = 1; i < 3; ++i) {
        auto ri = replicas[i]->get_record(key);
        ASSERT_EQ(r0.has_value(), ri.has_value()) << "trial " << trial << " key " << key;
        if (r0) {
          EXPECT_EQ(r0->value, ri->value) << "trial " << trial << " key " << key;
          EXPECT_EQ(r0->version, ri->version) << "trial " << trial << " key " << key;
        }
      }
    }
  }
}

// Tests that deletions interleaved with writes (and writes reviving deleted keys with another type) converge
// under any arrival order with duplicates: every replica ends with the same records, tombstones and versions
// included, and the same keys absent (issue 15, defect 13).
TEST(MergeProperty, DeletesInterleavedWithWritesConverge) {
  constexpr int kTrials = 300;
  const std::vector<std::string> keys = {"a", "b", "c"};
  int ended_deleted = 0;
  int ended_revived = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    std::mt19937_64 rng(1000 + static_cast<uint64_t>(trial));
    std::vector<std::unique_ptr<KnowledgeBase>> replicas;
    for (WriterId w = 1; w <= 3; ++w) replicas.push_back(std::make_unique<KnowledgeBase>(w));
    std::vector<std::pair<size_t, Record>> in_flight;
    for (int step = 0; step < 40; ++step) {
      size_t who = rng() % 3;
      if (!in_flight.empty() && rng() % 3 == 0) {
        const auto& [from, rec] = in_flight[rng() % in_flight.size()];
        if (from != who) (void)replicas[who]->apply_remote(rec);
      }
      const std::string& key = keys[rng() % keys.size()];
      switch (rng() % 3) {
        case 0:
          ASSERT_TRUE(replicas[who]->erase(key).ok());
          break;
        case 1:
          ASSERT_TRUE(replicas[who]->set(key, static_cast<int64_t>(rng() % 1000)).ok());
          break;
        default:
          ASSERT_TRUE(replicas[who]->set(key, std::string(1 + rng() % 3, 'x')).ok());
          break;
      }
      for (Record& r : replicas[who]->collect_deltas()) in_flight.emplace_back(who, std::move(r));
    }
    deliver_all(replicas, in_flight, rng);
    const std::vector<Record> all0 = replicas[0]->all_records();
    for (size_t i = 1; i < 3; ++i) {
      ASSERT_EQ(all0, replicas[i]->all_records()) << "trial " << trial << " replica " << i;
      ASSERT_EQ(replicas[0]->records(), replicas[i]->records()) << "trial " << trial << " replica " << i;
    }
    for (const Record& r : all0) {
      EXPECT_EQ(replicas[0]->get(r.key).has_value(), !is_deleted(r.value)) << "trial " << trial;
      if (is_deleted(r.value)) ++ended_deleted;
    }
    // A key whose winning write came after some deletion of it (in version order) was revived.
    for (const Record& r : all0) {
      if (is_deleted(r.value)) continue;
      for (const auto& [from, rec] : in_flight) {
        if (rec.key == r.key && is_deleted(rec.value) && rec.version < r.version) {
          ++ended_revived;
          break;
        }
      }
    }
  }
  // The trials exercise both outcomes, so the property is not vacuous.
  EXPECT_GT(ended_deleted, kTrials / 4);
  EXPECT_GT(ended_revived, kTrials / 4);
}

}  // namespace
}  // namespace flotilla::kb
