#include "kb/snapshot.h"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

#include "kb/codec.h"
#include "kb/unique_fd.h"

namespace flotilla::kb {
namespace {

constexpr char kMagic[8] = {'F', 'L', 'K', 'B', 'S', 'N', 'P', '1'};
constexpr uint32_t kFormatVersion = 1;
constexpr size_t kDigestBytes = crypto_generichash_BYTES;  // 32
constexpr size_t kHeaderBytes = sizeof(kMagic) + 4 + 4;
constexpr off_t kMaxSnapshotBytes = off_t{1} << 30;

Status os_error(const std::string& what, const std::string& path) {
  return Status::error(what + " " + path + ": " + std::strerror(errno));
}

bool write_all(int fd, const uint8_t* p, size_t n) {
  while (n > 0) {
    ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

std::string parent_dir(const std::string& path) {
  size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

Status save_snapshot(const KnowledgeBase& kb, const std::string& path) {
  if (sodium_init() < 0) return Status::error("libsodium failed to initialise");
  std::vector<Record> all = kb.all_records();  // tombstones too: a deleted key must not come back
  std::vector<uint8_t> buf;
  ByteWriter w(buf);
  w.bytes(std::string_view(kMagic, sizeof(kMagic)));
  w.u32(kFormatVersion);
  w.u32(static_cast<uint32_t>(all.size()));
  for (const Record& r : all) encode_record(r, w);
  uint8_t digest[kDigestBytes];
  crypto_generichash(digest, sizeof(digest), buf.data(), buf.size(), nullptr, 0);
  w.bytes(std::span<const uint8_t>(digest, sizeof(digest)));

  const std::string tmp = path + ".tmp";
  UniqueFd fd(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600));
  if (!fd) return os_error("cannot create", tmp);
  if (!write_all(fd.get(), buf.data(), buf.size()) || ::fsync(fd.get()) != 0) {
    Status s = os_error("cannot write", tmp);
    ::unlink(tmp.c_str());
    return s;
  }
  fd.reset();
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    Status s = os_error("cannot rename onto", path);
    ::unlink(tmp.c_str());
    return s;
  }
  UniqueFd dir(::open(parent_dir(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (dir) (void)::fsync(dir.get());  // make the rename itself durable
  return Status();
}

Status load_snapshot(const std::string& path, KnowledgeBase& kb, size_t* records_loaded) {
  if (sodium_init() < 0) return Status::error("libsodium failed to initialise");
  // O_NONBLOCK: a FIFO in its place must not block the start (it is refused below).
  UniqueFd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY));
  if (!fd) return os_error("cannot open snapshot", path);
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) return os_error("cannot stat snapshot", path);
  if (!S_ISREG(st.st_mode)) return Status::error("snapshot " + path + ": not a regular file");
  if (st.st_size > kMaxSnapshotBytes) return Status::error("snapshot " + path + ": larger than 1 GiB");
  std::vector<uint8_t> buf(static_cast<size_t>(st.st_size));
  size_t got = 0;
  while (got < buf.size()) {
    ssize_t r = ::read(fd.get(), buf.data() + got, buf.size() - got);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return os_error("cannot read snapshot", path);
    if (r == 0) break;
    got += static_cast<size_t>(r);
  }
  buf.resize(got);

  const std::string where = "snapshot " + path + ": ";
  if (buf.size() < kHeaderBytes + kDigestBytes)
    return Status::error(where + "truncated (" + std::to_string(buf.size()) + " bytes)");
  if (std::memcmp(buf.data(), kMagic, sizeof(kMagic)) != 0)
    return Status::error(where + "not a Flotilla snapshot (bad magic)");
  const size_t body = buf.size() - kDigestBytes;
  uint8_t digest[kDigestBytes];
  crypto_generichash(digest, sizeof(digest), buf.data(), body, nullptr, 0);
  if (sodium_memcmp(digest, buf.data() + body, kDigestBytes) != 0) {
    return Status::error(where + "checksum mismatch (truncated or corrupted)");
  }
  ByteReader in(std::span<const uint8_t>(buf.data(), body));
  std::span<const uint8_t> skip;
  uint32_t version = 0, count = 0;
  (void)in.bytes(sizeof(kMagic), skip);
  (void)in.u32(version);
  (void)in.u32(count);
  if (version != kFormatVersion)
    return Status::error(where + "format version " + std::to_string(version) + " not supported");
  std::vector<Record> records;
  std::span<const uint8_t> rest;
  (void)in.bytes(in.remaining(), rest);
  if (Status s = decode_records(rest, count, LocalKeys::kAccept, records); !s.ok()) {
    return Status::error(where + s.message());
  }
  for (const Record& r : records) (void)kb.restore(r);
  if (records_loaded != nullptr) *records_loaded = records.size();
  return Status();
}

Status quarantine_snapshot(const std::string& path, std::string& moved_to) {
  const std::string base = path + ".corrupt-" + std::to_string(::time(nullptr));
  for (int n = 0; n < 100; ++n) {
    const std::string target = n == 0 ? base : base + "-" + std::to_string(n);
    struct stat st {};
    if (::lstat(target.c_str(), &st) == 0) continue;  // an older one from the same second: keep it too
    if (::rename(path.c_str(), target.c_str()) != 0) return os_error("cannot move aside", path);
    UniqueFd dir(::open(parent_dir(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (dir) (void)::fsync(dir.get());
    moved_to = target;
    return Status();
  }
  return Status::error("cannot move aside " + path + ": " + base + " and 99 more names are taken");
}

}  // namespace flotilla::kb
