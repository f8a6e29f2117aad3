// Helpers shared by the libFuzzer targets: a fuzzer input read as a few control bytes then a body, and an
// invariant check that names the broken condition before aborting (libFuzzer then saves the input).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string_view>

/// Aborts, naming the condition and its line, when `cond` is false (a broken invariant is a fuzzer finding).
#define FLOTILLA_FUZZ_CHECK(cond)                                                             \
  do {                                                                                        \
    if (!(cond)) {                                                                            \
      std::fprintf(stderr, "fuzz invariant broken: %s (%s:%d)\n", #cond, __FILE__, __LINE__); \
      std::abort();                                                                           \
    }                                                                                         \
  } while (0)

namespace flotilla::fuzz {

/// Consumes a fuzzer input from the front; reads past the end give zeros and empty spans.
class FuzzInput {
 public:
  FuzzInput(const uint8_t* data, size_t size) : bytes_(data, size) {}

  /// The next byte, or 0 when none is left.
  uint8_t take_byte() {
    if (bytes_.empty()) return 0;
    const uint8_t b = bytes_.front();
    bytes_ = bytes_.subspan(1);
    return b;
  }
  /// The next `n` bytes as a little-endian number (n <= 8).
  uint64_t take_uint(size_t n) {
    uint64_t v = 0;
    for (size_t i = 0; i < n; ++i) v |= static_cast<uint64_t>(take_byte()) << (8 * i);
    return v;
  }
  /// Up to `n` next bytes.
  std::span<const uint8_t> take_bytes(size_t n) {
    const size_t k = n < bytes_.size() ? n : bytes_.size();
    std::span<const uint8_t> out = bytes_.first(k);
    bytes_ = bytes_.subspan(k);
    return out;
  }
  /// Everything left, as bytes.
  std::span<const uint8_t> rest() {
    std::span<const uint8_t> out = bytes_;
    bytes_ = {};
    return out;
  }
  /// Everything left, as text.
  std::string_view rest_text() {
    std::span<const uint8_t> r = rest();
    return {reinterpret_cast<const char*>(r.data()), r.size()};
  }
  /// Bytes not yet consumed.
  size_t remaining() const { return bytes_.size(); }

 private:
  std::span<const uint8_t> bytes_;
};

}  // namespace flotilla::fuzz
