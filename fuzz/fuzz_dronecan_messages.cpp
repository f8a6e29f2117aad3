// Feeds arbitrary transfer payloads to each DroneCAN message decoder; the first byte picks one of
// uavcan.protocol.NodeStatus, equipment.esc.Status, equipment.gnss.Fix2, equipment.esc.RawCommand and
// equipment.actuator.ArrayCommand (as DroneCanNode dispatches a reassembled transfer by data type id).
// Invariants: a decoded message re-encodes (so every field is within its DSDL bit width and array capacity),
// and encoding is a fixpoint after one decode (decode(encode(m)) encodes to the same bytes; comparing bytes,
// not values, keeps float16 NaNs comparable). Fixed-size messages re-encode to the bytes they came from.
#include <cstdint>
#include <vector>

#include "fuzz/fuzz_input.h"
#include "hal/dronecan/actuator_array_command.h"
#include "hal/dronecan/esc_raw_command.h"
#include "hal/dronecan/esc_status.h"
#include "hal/dronecan/gnss_fix2.h"
#include "hal/dronecan/node_status.h"

namespace {

using namespace flotilla::hal;
using namespace flotilla::hal::dronecan;

// decode -> encode -> decode -> encode; the two encodings must agree. Returns the first encoding, if any.
template <typename Decode>
std::vector<uint8_t> round_trip(std::span<const uint8_t> payload, Decode decode) {
  const auto msg = decode(payload);
  if (!msg.ok()) {
    FLOTILLA_FUZZ_CHECK(!msg.error().empty());
    return {};
  }
  const auto bytes = encode(msg.value());
  FLOTILLA_FUZZ_CHECK(bytes.ok());
  const auto again = decode(bytes.value());
  FLOTILLA_FUZZ_CHECK(again.ok());
  const auto bytes_again = encode(again.value());
  FLOTILLA_FUZZ_CHECK(bytes_again.ok() && bytes_again.value() == bytes.value());
  return bytes.value();
}

bool prefix_of(const std::vector<uint8_t>& a, std::span<const uint8_t> b) {
  return a.size() <= b.size() && std::equal(a.begin(), a.end(), b.begin());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  flotilla::fuzz::FuzzInput in(data, size);
  const uint8_t which = in.take_byte() % 5;
  const std::span<const uint8_t> payload = in.rest();
  switch (which) {
    case 0: {
      const auto out = round_trip(payload, decode_node_status);
      FLOTILLA_FUZZ_CHECK(out.empty() || prefix_of(out, payload));
      break;
    }
    case 1:
      (void)round_trip(payload, decode_esc_status);
      break;
    case 2:
      (void)round_trip(payload, decode_gnss_fix2);
      break;
    case 3:
      (void)round_trip(payload, decode_esc_raw_command);
      break;
    case 4: {
      const auto out = round_trip(payload, decode_actuator_array_command);
      if (!out.empty()) FLOTILLA_FUZZ_CHECK(out.size() == payload.size());
      break;
    }
  }
  return 0;
}
