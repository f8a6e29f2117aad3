// FakeGpsUart: the test side of a real pseudo-terminal pair, playing a u-blox receiver on a UART.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tests/support/pty_pair.h"

namespace flotilla::hal::navio2::testing {

class FakeGpsUart : public flotilla::testing::PtyPair {
 public:
  /// The tty the host opens (navio2.gps_uart).
  const std::string& tty() const { return slave_path(); }

  /// Writes bytes as the receiver would send them.
  bool send(const std::vector<uint8_t>& bytes) { return write_bytes(bytes.data(), bytes.size()); }

  /// Everything the host wrote within `timeout_ms`.
  std::vector<uint8_t> receive(int timeout_ms) {
    const std::string bytes = read_all(timeout_ms);
    return {bytes.begin(), bytes.end()};
  }
};

}  // namespace flotilla::hal::navio2::testing
