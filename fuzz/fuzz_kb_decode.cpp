// Feeds arbitrary bytes to the record decoder. The first byte picks the claimed record count, the rest is
// the body. Any decoded record must re-encode to exactly the bytes it came from (the codec is canonical),
// and a tombstone (type 6) must carry no payload.
#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "kb/codec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const uint32_t count = data[0] % 16;
  std::span<const uint8_t> body(data + 1, size - 1);
  std::vector<flotilla::kb::Record> out;
  flotilla::Status s = flotilla::kb::decode_records(body, count, flotilla::kb::LocalKeys::kReject, out);
  if (s.ok()) {
    if (out.size() != count) std::abort();
    for (const flotilla::kb::Record& r : out) {
      const size_t fixed = 1 + r.key.size() + 1 + 8 + 8;
      if (flotilla::kb::is_deleted(r.value) != (flotilla::kb::encoded_size(r) == fixed)) std::abort();
    }
    std::vector<uint8_t> again = flotilla::kb::encode_records(out);
    if (again.size() != body.size() || !std::equal(again.begin(), again.end(), body.begin())) std::abort();
  } else if (!out.empty() || s.message().empty()) {
    std::abort();
  }
  return 0;
}
