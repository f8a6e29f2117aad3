#include "verify/campaign/atomic_write.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "kb/unique_fd.h"

namespace flotilla::verify {

Status write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    UniqueFd fd(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
    if (!fd) return Status::error(tmp + ": cannot create: " + std::strerror(errno));
    size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = ::write(fd.get(), text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return Status::error(tmp + ": write failed: " + std::strerror(errno));
      done += static_cast<size_t>(n);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    return Status::error(path + ": cannot replace: " + std::strerror(errno));
  return Status();
}

}  // namespace flotilla::verify
