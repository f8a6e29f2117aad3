// Helpers shared by the gossip tests: temporary folders, key files, polling until a condition holds.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/scoped_temp_dir.h"

namespace flotilla::kb::testing {

/// A fresh folder /tmp/flotilla-gossip-XXXXXX, removed with everything in it on destruction.
class TempDir : public flotilla::testing::ScopedTempDir {
 public:
  TempDir() : ScopedTempDir("gossip") {}
};

/// Writes `bytes` to `path` with permission bits `mode`.
inline void write_file(const std::string& path, const std::vector<uint8_t>& bytes, mode_t mode) {
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (fd < 0) return;
  if (!bytes.empty()) (void)!::write(fd, bytes.data(), bytes.size());
  ::close(fd);
  ::chmod(path.c_str(), mode);
}

/// 32 bytes 0, 1, 2, ... 31 (a fixed test key).
inline std::vector<uint8_t> test_key_bytes() {
  std::vector<uint8_t> k(32);
  for (size_t i = 0; i < k.size(); ++i) k[i] = static_cast<uint8_t>(i);
  return k;
}

/// Seconds on the steady clock (the "loop clock" the tests hand to send()).
inline double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Calls `tick(now)` every `period_s` until `done()` holds or `limit_s` passes; returns done(). The limit is
/// a generous safety net against hanging, not a timing assertion.
inline bool pump_until(const std::function<void(double)>& tick, const std::function<bool()>& done,
                       double limit_s = 20.0, double period_s = 0.002) {
  const double end = now_s() + limit_s;
  while (now_s() < end) {
    tick(now_s());
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::duration<double>(period_s));
  }
  return done();
}

}  // namespace flotilla::kb::testing
