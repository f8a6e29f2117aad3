#include "kb/key_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <sodium.h>

#include "kb/unique_fd.h"

namespace flotilla::kb {

Status load_key_file(const std::string& path, GossipKey& out) {
  const std::string where = "key_file " + path + ": ";
  UniqueFd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY));
  if (!fd) return Status::error(where + "cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) return Status::error(where + "cannot stat: " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) return Status::error(where + "not a regular file");
  const unsigned mode = st.st_mode & 07777;
  if (mode != 0600 && mode != 0400) {
    char found[8];
    std::snprintf(found, sizeof(found), "%04o", mode);
    return Status::error(where + "mode " + found + ", must be 0600 or 0400 (chmod 600 " + path + ")");
  }
  if (st.st_uid != ::geteuid()) {
    return Status::error(where + "owned by uid " + std::to_string(st.st_uid) +
                         ", must be owned by the user this runs as (uid " + std::to_string(::geteuid()) +
                         ")");
  }
  if (st.st_size != static_cast<off_t>(kGossipKeyBytes)) {
    return Status::error(where + std::to_string(st.st_size) + " bytes, must be exactly 32 raw bytes");
  }
  GossipKey key{};
  size_t got = 0;
  while (got < key.size()) {
    ssize_t r = ::read(fd.get(), key.data() + got, key.size() - got);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return Status::error(where + "cannot read: " + std::strerror(errno));
    if (r == 0) return Status::error(where + "shorter than 32 bytes while reading");
    got += static_cast<size_t>(r);
  }
  out = key;
  return Status();
}

namespace {

std::string folder_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

Status write_new_key_file(const std::string& path) {
  const std::string where = "key_file " + path + ": ";
  if (::sodium_init() < 0) return Status::error(where + "libsodium failed to initialise");
  // O_EXCL: never replace a key; O_NOFOLLOW: never write through a link someone left there.
  UniqueFd fd(::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600));
  if (!fd) {
    return Status::error(where + "cannot create: " + std::strerror(errno) +
                         (errno == EEXIST ? " (a key is never overwritten: remove the old one first)" : ""));
  }
  GossipKey key{};
  ::randombytes_buf(key.data(), key.size());
  auto fail = [&](const std::string& what) {
    const int saved = errno;
    sodium_memzero(key.data(), key.size());
    ::unlink(path.c_str());
    return Status::error(where + what + ": " + std::strerror(saved));
  };
  // The umask may have taken bits away, never added any; set exactly 0600.
  if (::fchmod(fd.get(), 0600) != 0) return fail("cannot chmod 600");
  size_t put = 0;
  while (put < key.size()) {
    const ssize_t w = ::write(fd.get(), key.data() + put, key.size() - put);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) return fail("cannot write");
    put += static_cast<size_t>(w);
  }
  sodium_memzero(key.data(), key.size());
  if (::fsync(fd.get()) != 0) return fail("cannot fsync");
  const std::string folder = folder_of(path);
  UniqueFd dir(::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (!dir || ::fsync(dir.get()) != 0) return fail("cannot fsync the folder " + folder);
  return Status();
}

}  // namespace flotilla::kb
