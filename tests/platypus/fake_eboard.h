// FakeEboard: the test side of a real pseudo-terminal pair, playing the Lutra e-board.
#pragma once

#include <fcntl.h>

#include <string>
#include <string_view>

#include "tests/support/pty_pair.h"

namespace flotilla::hal::platypus::testing {

class FakeEboard : public flotilla::testing::PtyPair {
 public:
  /// Writes bytes as the board would send them.
  bool send(std::string_view bytes) { return write_bytes(bytes.data(), bytes.size()); }

  /// Everything the host wrote within `timeout_ms`.
  std::string receive(int timeout_ms) { return read_all(timeout_ms); }
};

}  // namespace flotilla::hal::platypus::testing
