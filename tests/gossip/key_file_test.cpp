#include "kb/key_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

#include "gossip_test_util.h"

namespace flotilla::kb {
namespace {

using testing::TempDir;
using testing::test_key_bytes;
using testing::write_file;

// Tests that a 32-byte file with mode 0600 loads byte for byte.
TEST(KeyFileTest, LoadsA32ByteOwnerOnlyFile) {
  TempDir dir;
  const std::string path = dir.path() + "/fleet.key";
  write_file(path, test_key_bytes(), 0600);
  GossipKey key{};
  Status s = load_key_file(path, key);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(key[0], 0);
  EXPECT_EQ(key[31], 31);
}

// Tests that a key readable by the group is refused with a message naming the mode and the fix.
TEST(KeyFileTest, RefusesAGroupReadableFile) {
  TempDir dir;
  const std::string path = dir.path() + "/fleet.key";
  write_file(path, test_key_bytes(), 0640);
  GossipKey key{};
  Status s = load_key_file(path, key);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("mode 0640, must be 0600 or 0400"), std::string::npos) << s.message();
}

// Tests that a key of the wrong length is refused with a message naming the length.
TEST(KeyFileTest, RefusesAWrongLength) {
  TempDir dir;
  const std::string path = dir.path() + "/fleet.key";
  std::vector<uint8_t> bytes = test_key_bytes();
  bytes.push_back('\n');
  write_file(path, bytes, 0600);
  GossipKey key{};
  Status s = load_key_file(path, key);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("33 bytes, must be exactly 32"), std::string::npos) << s.message();
}

// Tests that a missing key file is refused with its path in the message.
TEST(KeyFileTest, RefusesAMissingFile) {
  GossipKey key{};
  Status s = load_key_file("/nonexistent/fleet.key", key);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/nonexistent/fleet.key"), std::string::npos);
}

// Tests that a read-only key (mode 0400, as ssh keys and systemd credentials are) loads (issue 15,
// defect 22).
TEST(KeyFileTest, LoadsAReadOnlyFile) {
  TempDir dir;
  const std::string path = dir.path() + "/fleet.key";
  write_file(path, test_key_bytes(), 0400);
  GossipKey key{};
  Status s = load_key_file(path, key);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(key[31], 31);
}

// Tests that a key owned by another user is refused, naming both uids (only root can make such a file).
TEST(KeyFileTest, RefusesAFileOwnedByAnotherUser) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to chown a file to another user";
  TempDir dir;
  const std::string path = dir.path() + "/fleet.key";
  write_file(path, test_key_bytes(), 0600);
  ASSERT_EQ(::chown(path.c_str(), 12345, 12345), 0);
  GossipKey key{};
  Status s = load_key_file(path, key);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("owned by uid 12345, must be owned by the user this runs as (uid 0)"),
            std::string::npos)
      << s.message();
}

// Tests that write_new_key_file() writes 32 random bytes, mode 0600, that load_key_file() accepts, and a
// different key each time (issue 15, defect 22).
TEST(KeyFileTest, GeneratedKeyLoads) {
  TempDir dir;
  const std::string a = dir.path() + "/a.key", b = dir.path() + "/b.key";
  const mode_t old_umask = ::umask(0077);  // bits the umask takes away must not change the mode
  ASSERT_TRUE(write_new_key_file(a).ok());
  ::umask(old_umask);
  ASSERT_TRUE(write_new_key_file(b).ok());
  struct stat st {};
  ASSERT_EQ(::stat(a.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  EXPECT_EQ(st.st_size, 32);
  GossipKey ka{}, kb{};
  ASSERT_TRUE(load_key_file(a, ka).ok());
  ASSERT_TRUE(load_key_file(b, kb).ok());
  EXPECT_NE(ka, kb);
  EXPECT_NE(ka, GossipKey{});
}

// Tests that generating over an existing file is refused and leaves the file as it was.
TEST(KeyFileTest, GenerateNeverOverwrites) {
  TempDir dir;
  const std::string path = dir.path() + "/fleet.key";
  write_file(path, test_key_bytes(), 0600);
  Status s = write_new_key_file(path);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("a key is never overwritten"), std::string::npos) << s.message();
  GossipKey key{};
  ASSERT_TRUE(load_key_file(path, key).ok());
  EXPECT_EQ(key[31], 31);
  EXPECT_FALSE(write_new_key_file(dir.path() + "/no/such/folder/fleet.key").ok());
}

}  // namespace
}  // namespace flotilla::kb
