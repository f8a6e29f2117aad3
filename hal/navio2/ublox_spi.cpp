#include "hal/navio2/ublox_spi.h"

#include <algorithm>
#include <array>
#include <vector>

namespace flotilla::hal::navio2 {

Status UbloxSpi::enable_nav_pvt() {
  return send(encode_cfg_msg_rate(kUbxClassNav, kUbxIdNavPvt, 1));
}

bool UbloxSpi::drain_frames() {
  return take_nav_pvt(parser_, latest_, stats_.nav_pvt, stats_.other_messages);
}

bool UbloxSpi::poll() {
  std::array<uint8_t, kChunkBytes> tx;
  tx.fill(0xFF);
  std::array<uint8_t, kChunkBytes> rx{};
  bool got = false;
  for (size_t i = 0; i < kMaxChunksPerPoll; ++i) {
    Status s = spi_.transfer(tx, rx);
    if (!s.ok()) {
      ++stats_.transfer_failures;
      last_error_ = s.message();
      break;
    }
    ++stats_.transfers;
    parser_.feed(rx);
    got = drain_frames() || got;
    if (std::all_of(rx.begin(), rx.end(), [](uint8_t b) { return b == 0xFF; })) break;
  }
  return got;
}

Status UbloxSpi::send(std::span<const uint8_t> frame) {
  std::vector<uint8_t> rx(frame.size());
  Status s = spi_.transfer(frame, rx);
  if (!s.ok()) {
    ++stats_.transfer_failures;
    last_error_ = s.message();
    return s;
  }
  ++stats_.transfers;
  parser_.feed(rx);
  drain_frames();
  return Status{};
}

}  // namespace flotilla::hal::navio2
