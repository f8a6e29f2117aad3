#include "hal/navio2/ublox_serial.h"

#include <array>
#include <string_view>

namespace flotilla::hal::navio2 {

Status UbloxSerial::enable_nav_pvt() {
  return send(encode_cfg_msg_rate(kUbxClassNav, kUbxIdNavPvt, 1));
}

Status UbloxSerial::send(std::span<const uint8_t> frame) {
  const std::string_view bytes(reinterpret_cast<const char*>(frame.data()), frame.size());
  Status s = port_->write_all(bytes, /*timeout_ms=*/0);
  if (!s.ok()) {
    ++stats_.port_failures;
    last_error_ = s.message();
  }
  return s;
}

bool UbloxSerial::poll() {
  std::array<char, kReadBytes> buf;
  bool got = false;
  for (size_t i = 0; i < kMaxReadsPerPoll; ++i) {
    auto n = port_->read(buf, /*timeout_ms=*/0);
    if (!n.ok()) {
      ++stats_.port_failures;
      last_error_ = n.error();
      break;
    }
    if (n.value() == 0) break;
    stats_.bytes += n.value();
    parser_.feed({reinterpret_cast<const uint8_t*>(buf.data()), n.value()});
    got = take_nav_pvt(parser_, latest_, stats_.nav_pvt, stats_.other_messages) || got;
    if (n.value() < buf.size()) break;  // drained what was waiting
  }
  return got;
}

}  // namespace flotilla::hal::navio2
