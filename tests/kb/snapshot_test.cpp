#include "kb/snapshot.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "tests/support/scoped_temp_dir.h"

namespace flotilla::kb {
namespace {

class SnapshotTest : public ::testing::Test {
 protected:
  std::vector<uint8_t> read_file() {
    std::ifstream f(path_, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(f), {});
  }
  void write_file(const std::vector<uint8_t>& b) {
    std::ofstream f(path_, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  }
  flotilla::testing::ScopedTempDir dir_{"snap"};
  std::string path_ = dir_.path() + "/kb.snap";
};

void fill(KnowledgeBase& kb) {
  ASSERT_TRUE(kb.set("agent.a.location", std::vector<double>{1, 2, 3}).ok());
  ASSERT_TRUE(kb.set("agent.a.name", std::string("alpha")).ok());
  ASSERT_TRUE(kb.set(".local.counter", int64_t{5}).ok());
  (void)kb.apply_remote(Record{"agent.b.speed", 1.25, {77, 3}});
}

// Tests that save then load reproduces every record with its version, local keys included.
TEST_F(SnapshotTest, RoundTripsRecordsAndVersions) {
  KnowledgeBase a(1);
  fill(a);
  ASSERT_TRUE(save_snapshot(a, path_).ok());
  KnowledgeBase b(1);
  size_t loaded = 0;
  Status s = load_snapshot(path_, b, &loaded);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(loaded, 4u);
  EXPECT_EQ(a.records(), b.records());
  EXPECT_GE(b.clock(), 77u);
  struct stat st {};
  ASSERT_EQ(stat(path_.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
}

// Tests that a snapshot keeps tombstones (issue 15, defect 13): after a restart the deleted keys are still
// absent, and a peer's stale copy of the old value (or the old value restored late) cannot revive them; the
// file stays format version 1.
TEST_F(SnapshotTest, KeepsTombstonesSoAStaleRecordCannotRevive) {
  KnowledgeBase a(1);
  fill(a);
  const Record old_speed = *a.get_record("agent.b.speed");
  ASSERT_TRUE(a.erase("agent.b.speed").ok());
  ASSERT_TRUE(a.erase("agent.a.name").ok());
  ASSERT_TRUE(a.erase(".local.counter").ok());
  ASSERT_TRUE(save_snapshot(a, path_).ok());
  const std::vector<uint8_t> bytes = read_file();
  ASSERT_GE(bytes.size(), 12u);
  EXPECT_EQ(bytes[8], 1);  // format version 1: the record codec just has one more type

  KnowledgeBase b(1);
  size_t loaded = 0;
  ASSERT_TRUE(load_snapshot(path_, b, &loaded).ok());
  EXPECT_EQ(loaded, 4u);
  EXPECT_EQ(b.all_records(), a.all_records());
  for (const char* key : {"agent.b.speed", "agent.a.name", ".local.counter"})
    EXPECT_FALSE(b.get(key).has_value()) << key;
  ASSERT_EQ(b.records().size(), 1u);
  EXPECT_EQ(b.apply_remote(old_speed), ApplyResult::kStale);
  EXPECT_FALSE(b.get("agent.b.speed").has_value());

  // Loading into a KB that already holds the old values (older than the deletions) deletes them.
  KnowledgeBase c(1);
  fill(c);
  ASSERT_TRUE(load_snapshot(path_, c).ok());
  EXPECT_FALSE(c.get("agent.b.speed").has_value());
  EXPECT_FALSE(c.get("agent.a.name").has_value());
}

// Tests that every truncation of a snapshot is rejected and the KB is left unchanged.
TEST_F(SnapshotTest, RejectsTruncation) {
  KnowledgeBase a(1);
  fill(a);
  ASSERT_TRUE(save_snapshot(a, path_).ok());
  auto good = read_file();
  for (size_t n = 0; n < good.size(); n += 7) {
    write_file(std::vector<uint8_t>(good.begin(), good.begin() + static_cast<long>(n)));
    KnowledgeBase b(2);
    ASSERT_TRUE(b.set("keep", int64_t{1}).ok());
    Status s = load_snapshot(path_, b);
    EXPECT_FALSE(s.ok()) << n;
    EXPECT_EQ(b.records().size(), 1u);
  }
}

// Tests that a flipped bit anywhere is caught by the checksum with a clear message.
TEST_F(SnapshotTest, RejectsCorruption) {
  KnowledgeBase a(1);
  fill(a);
  ASSERT_TRUE(save_snapshot(a, path_).ok());
  auto good = read_file();
  for (size_t i = 0; i < good.size(); ++i) {
    auto bad = good;
    bad[i] ^= 0x10;
    write_file(bad);
    KnowledgeBase b(2);
    Status s = load_snapshot(path_, b);
    ASSERT_FALSE(s.ok()) << i;
    EXPECT_TRUE(s.message().find("checksum") != std::string::npos ||
                s.message().find("magic") != std::string::npos)
        << s.message();
    EXPECT_TRUE(b.records().empty());
  }
}

// Tests that a snapshot moved aside keeps its bytes under PATH.corrupt-<seconds>, and a second one in the
// same second gets its own name.
TEST_F(SnapshotTest, QuarantineKeepsTheFile) {
  write_file({1, 2, 3});
  std::string first, second;
  ASSERT_TRUE(quarantine_snapshot(path_, first).ok());
  EXPECT_EQ(first.rfind(path_ + ".corrupt-", 0), 0u) << first;
  struct stat st {};
  EXPECT_NE(::stat(path_.c_str(), &st), 0);
  write_file({4});
  ASSERT_TRUE(quarantine_snapshot(path_, second).ok());
  EXPECT_NE(first, second);
  std::ifstream in(first, std::ios::binary);
  EXPECT_EQ(std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {}), (std::vector<uint8_t>{1, 2, 3}));
  std::remove(first.c_str());
  std::remove(second.c_str());
}

// Tests that a FIFO in the snapshot's place is refused at once instead of blocking the load in open().
TEST_F(SnapshotTest, RefusesAFifoWithoutBlocking) {
  ASSERT_EQ(::mkfifo(path_.c_str(), 0600), 0);
  KnowledgeBase kb(1);
  Status s = load_snapshot(path_, kb);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("not a regular file"), std::string::npos) << s.message();
}

// Tests that a missing file is one clear error naming the path.
TEST_F(SnapshotTest, MissingFileNamesPath) {
  KnowledgeBase b(2);
  Status s = load_snapshot(path_, b);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(path_), std::string::npos);
}

// Tests that a save replaces an older snapshot atomically (no temp file left behind).
TEST_F(SnapshotTest, ReplacesAtomically) {
  KnowledgeBase a(1);
  ASSERT_TRUE(a.set("v", int64_t{1}).ok());
  ASSERT_TRUE(save_snapshot(a, path_).ok());
  ASSERT_TRUE(a.set("v", int64_t{2}).ok());
  ASSERT_TRUE(save_snapshot(a, path_).ok());
  EXPECT_NE(access((path_ + ".tmp").c_str(), F_OK), 0);
  KnowledgeBase b(3);
  ASSERT_TRUE(load_snapshot(path_, b).ok());
  EXPECT_EQ(b.get_int("v"), 2);
}

}  // namespace
}  // namespace flotilla::kb
