// Feeds an arbitrary byte stream to the u-blox UBX parser (UbxParser, as ublox_spi reads it) and every
// NAV-PVT frame in it to decode_nav_pvt; also decodes the first 92 bytes as a NAV-PVT payload directly, so
// the decoder sees every payload without the fuzzer having to forge a checksum. The first byte sets the
// chunk size the stream is fed in.
// Invariants: the frames do not depend on how the stream is chunked; each frame re-encodes to bytes that are
// in the stream and that a fresh parser reads back as the same frame; no frame exceeds the parser's limit;
// a usable NAV-PVT fix has a position on the globe (|lat| <= 90, |lon| <= 180) and a 2D/3D fix type.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "fuzz/fuzz_input.h"
#include "hal/navio2/ubx.h"

namespace {

using namespace flotilla::hal::navio2;

constexpr size_t kMaxPayload = 256;

std::vector<UbxFrame> parse_all(std::span<const uint8_t> stream, size_t chunk) {
  UbxParser parser(kMaxPayload);
  std::vector<UbxFrame> frames;
  for (size_t at = 0; at < stream.size(); at += chunk) {
    parser.feed(stream.subspan(at, std::min(chunk, stream.size() - at)));
    while (auto f = parser.next_frame()) frames.push_back(std::move(*f));
  }
  return frames;
}

bool same(const UbxFrame& a, const UbxFrame& b) {
  return a.msg_class == b.msg_class && a.msg_id == b.msg_id && a.payload == b.payload;
}

void check_nav_pvt(const UbxFrame& frame) {
  const auto pvt = decode_nav_pvt(frame);
  const bool is_pvt = frame.msg_class == kUbxClassNav && frame.msg_id == kUbxIdNavPvt &&
                      frame.payload.size() == kNavPvtPayloadBytes;
  if (!pvt.ok()) {
    FLOTILLA_FUZZ_CHECK(!pvt.error().empty());
    return;
  }
  FLOTILLA_FUZZ_CHECK(is_pvt);
  const NavPvt& n = pvt.value();
  FLOTILLA_FUZZ_CHECK(static_cast<uint8_t>(n.fix_type) <= 5);
  if (n.usable()) {
    FLOTILLA_FUZZ_CHECK(std::fabs(n.latitude_deg) <= 90.0 && std::fabs(n.longitude_deg) <= 180.0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  flotilla::fuzz::FuzzInput in(data, size);
  const size_t chunk = 1 + in.take_byte() % 64;
  const std::span<const uint8_t> stream = in.rest();

  const std::vector<UbxFrame> frames = parse_all(stream, chunk);
  const std::vector<UbxFrame> whole = parse_all(stream, stream.size() + 1);
  FLOTILLA_FUZZ_CHECK(frames.size() == whole.size());
  for (size_t i = 0; i < frames.size(); ++i) {
    const UbxFrame& f = frames[i];
    FLOTILLA_FUZZ_CHECK(same(f, whole[i]));
    FLOTILLA_FUZZ_CHECK(f.payload.size() <= kMaxPayload);
    const auto bytes = encode_ubx(f.msg_class, f.msg_id, f.payload);
    FLOTILLA_FUZZ_CHECK(bytes.ok());
    FLOTILLA_FUZZ_CHECK(std::search(stream.begin(), stream.end(), bytes.value().begin(),
                                    bytes.value().end()) != stream.end());
    const std::vector<UbxFrame> again = parse_all(bytes.value(), bytes.value().size());
    FLOTILLA_FUZZ_CHECK(again.size() == 1 && same(again[0], f));
    check_nav_pvt(f);
  }

  UbxFrame direct;
  direct.msg_class = kUbxClassNav;
  direct.msg_id = kUbxIdNavPvt;
  direct.payload.assign(stream.begin(), stream.begin() + static_cast<std::ptrdiff_t>(std::min<size_t>(
                                                             stream.size(), kNavPvtPayloadBytes)));
  check_nav_pvt(direct);
  return 0;
}
