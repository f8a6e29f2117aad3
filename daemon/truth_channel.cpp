#include "daemon/truth_channel.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace flotilla::daemon {

Status TruthChannel::open(int fd, std::unique_ptr<TruthChannel>& out) {
  struct stat st {};
  if (::fstat(fd, &st) != 0)
    return Status::error("sil.truth_fd: " + std::to_string(fd) + " is not open: " + std::strerror(errno));
  if (!S_ISFIFO(st.st_mode))
    return Status::error("sil.truth_fd: " + std::to_string(fd) +
                         " is not a pipe (the SIL launcher passes one)");
  out.reset(new TruthChannel(fd));
  return Status();
}

bool TruthChannel::write(const TruthRecord& record) {
  if (broken_) return true;  // already said
  ssize_t n;
  do {
    n = ::write(fd_.get(), &record, sizeof(record));
  } while (n < 0 && errno == EINTR);
  broken_ = n != static_cast<ssize_t>(sizeof(record));  // EPIPE (SIGPIPE is ignored): the launcher is gone
  return !broken_;
}

void take_truth_records(std::string& bytes, std::vector<TruthRecord>& out) {
  const size_t whole = bytes.size() / sizeof(TruthRecord);
  for (size_t i = 0; i < whole; ++i) {
    TruthRecord r;
    std::memcpy(&r, bytes.data() + i * sizeof(TruthRecord), sizeof(TruthRecord));
    out.push_back(r);
  }
  bytes.erase(0, whole * sizeof(TruthRecord));
}

}  // namespace flotilla::daemon
