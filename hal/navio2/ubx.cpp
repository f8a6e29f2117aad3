#include "hal/navio2/ubx.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace flotilla::hal::navio2 {
namespace {

constexpr size_t kHeaderBytes = 6;  // sync1 sync2 class id len_lo len_hi

uint32_t u32(const uint8_t* p) {
  return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<uint32_t>(p[3]) << 24);
}
int32_t i32(const uint8_t* p) {
  return static_cast<int32_t>(u32(p));
}
uint16_t u16(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] | (p[1] << 8));
}

}  // namespace

std::pair<uint8_t, uint8_t> ubx_checksum(std::span<const uint8_t> bytes) {
  uint8_t a = 0, b = 0;
  for (uint8_t byte : bytes) {
    a = static_cast<uint8_t>(a + byte);
    b = static_cast<uint8_t>(b + a);
  }
  return {a, b};
}

Result<std::vector<uint8_t>> encode_ubx(uint8_t msg_class, uint8_t msg_id, std::span<const uint8_t> payload) {
  if (payload.size() > 0xFFFF) {
    return Result<std::vector<uint8_t>>::failure("UBX payload length " + std::to_string(payload.size()) +
                                                 " exceeds 65535");
  }
  std::vector<uint8_t> out{kUbxSync1,
                           kUbxSync2,
                           msg_class,
                           msg_id,
                           static_cast<uint8_t>(payload.size() & 0xFF),
                           static_cast<uint8_t>(payload.size() >> 8)};
  out.insert(out.end(), payload.begin(), payload.end());
  const auto [a, b] = ubx_checksum(std::span<const uint8_t>(out).subspan(2));
  out.push_back(a);
  out.push_back(b);
  return Result<std::vector<uint8_t>>(std::move(out));
}

std::vector<uint8_t> encode_cfg_msg_rate(uint8_t msg_class, uint8_t msg_id, uint8_t rate) {
  const uint8_t payload[3] = {msg_class, msg_id, rate};
  return encode_ubx(kUbxClassCfg, kUbxIdCfgMsg, payload).value();
}

void UbxParser::feed(std::span<const uint8_t> bytes) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
  scan();
}

void UbxParser::scan() {
  size_t pos = 0;
  for (;;) {
    // Hunt for the two sync characters.
    while (pos < buffer_.size() && buffer_[pos] != kUbxSync1) {
      ++pos;
      ++stats_.skipped_bytes;
    }
    if (pos + 1 >= buffer_.size()) break;  // need the second sync byte
    if (buffer_[pos + 1] != kUbxSync2) {
      ++pos;
      ++stats_.skipped_bytes;
      continue;
    }
    if (buffer_.size() - pos < kHeaderBytes) break;
    const size_t length = u16(&buffer_[pos + 4]);
    if (length > max_payload_bytes_) {
      ++stats_.oversize;
      ++pos;
      ++stats_.skipped_bytes;
      continue;
    }
    const size_t total = kHeaderBytes + length + 2;
    if (buffer_.size() - pos < total) break;
    const auto [a, b] = ubx_checksum(std::span<const uint8_t>(&buffer_[pos + 2], 4 + length));
    if (a != buffer_[pos + total - 2] || b != buffer_[pos + total - 1]) {
      ++stats_.checksum_errors;
      ++pos;  // rescan from the byte after this sync character
      ++stats_.skipped_bytes;
      continue;
    }
    UbxFrame frame;
    frame.msg_class = buffer_[pos + 2];
    frame.msg_id = buffer_[pos + 3];
    frame.payload.assign(buffer_.begin() + static_cast<std::ptrdiff_t>(pos + kHeaderBytes),
                         buffer_.begin() + static_cast<std::ptrdiff_t>(pos + kHeaderBytes + length));
    frames_.push_back(std::move(frame));
    ++stats_.frames;
    pos += total;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(pos));
}

std::optional<UbxFrame> UbxParser::next_frame() {
  if (frames_.empty()) return std::nullopt;
  UbxFrame f = std::move(frames_.front());
  frames_.pop_front();
  return f;
}

Result<NavPvt> decode_nav_pvt(const UbxFrame& frame) {
  using R = Result<NavPvt>;
  if (frame.msg_class != kUbxClassNav || frame.msg_id != kUbxIdNavPvt) {
    return R::failure("UBX class/id " + std::to_string(frame.msg_class) + "/" + std::to_string(frame.msg_id) +
                      " is not NAV-PVT 1/7");
  }
  if (frame.payload.size() != kNavPvtPayloadBytes) {
    return R::failure("NAV-PVT length " + std::to_string(frame.payload.size()) + " is not 92");
  }
  const uint8_t* p = frame.payload.data();
  NavPvt n;
  n.itow_ms = u32(p + 0);
  n.year = u16(p + 4);
  n.month = p[6];
  n.day = p[7];
  n.hour = p[8];
  n.minute = p[9];
  n.second = p[10];
  n.valid_flags = p[11];
  n.fix_type = p[20] <= 5 ? static_cast<UbxFixType>(p[20]) : UbxFixType::kNoFix;
  n.gnss_fix_ok = (p[21] & 0x01) != 0;
  n.satellites = p[23];
  n.longitude_deg = i32(p + 24) * 1e-7;
  n.latitude_deg = i32(p + 28) * 1e-7;
  // The fields are int32 (up to +-214.7 degrees); a receiver never sends a position off the globe, so such a
  // frame is corrupt even if its checksum (16 bits) passed.
  if (std::fabs(n.latitude_deg) > 90.0 || std::fabs(n.longitude_deg) > 180.0) {
    return R::failure("NAV-PVT position lat " + std::to_string(n.latitude_deg) + " lon " +
                      std::to_string(n.longitude_deg) + " outside [-90, 90] x [-180, 180]");
  }
  n.height_ellipsoid_m = i32(p + 32) * 1e-3;
  n.height_msl_m = i32(p + 36) * 1e-3;
  n.horizontal_accuracy_m = u32(p + 40) * 1e-3;
  n.vertical_accuracy_m = u32(p + 44) * 1e-3;
  n.velocity_north_mps = i32(p + 48) * 1e-3;
  n.velocity_east_mps = i32(p + 52) * 1e-3;
  n.velocity_down_mps = i32(p + 56) * 1e-3;
  n.ground_speed_mps = i32(p + 60) * 1e-3;
  n.heading_of_motion_deg = i32(p + 64) * 1e-5;
  n.speed_accuracy_mps = u32(p + 68) * 1e-3;
  n.heading_accuracy_deg = u32(p + 72) * 1e-5;
  n.pdop = u16(p + 76) * 0.01;
  return R(n);
}

bool take_nav_pvt(UbxParser& parser, std::optional<NavPvt>& latest, uint64_t& nav_pvt,
                  uint64_t& other_messages) {
  bool got = false;
  while (auto frame = parser.next_frame()) {
    auto pvt = decode_nav_pvt(*frame);
    if (pvt.ok()) {
      latest = pvt.value();
      ++nav_pvt;
      got = true;
    } else {
      ++other_messages;
    }
  }
  return got;
}

}  // namespace flotilla::hal::navio2
