// UBX, the u-blox binary protocol: framing, checksum, and the NAV-PVT navigation solution.
//
// Frame: 0xB5 0x62 | class | id | length (uint16 LE) | payload | ck_a ck_b, where the 8-bit Fletcher checksum
// runs over class, id, length and payload. The parser resynchronises after garbage or a bad checksum by
// rescanning from the byte after the rejected sync character.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "hal/result.h"
#include "kb/status.h"

namespace flotilla::hal::navio2 {

inline constexpr uint8_t kUbxSync1 = 0xB5;
inline constexpr uint8_t kUbxSync2 = 0x62;
inline constexpr uint8_t kUbxClassNav = 0x01;
inline constexpr uint8_t kUbxIdNavPvt = 0x07;
inline constexpr uint8_t kUbxClassCfg = 0x06;
inline constexpr uint8_t kUbxIdCfgMsg = 0x01;
inline constexpr uint16_t kNavPvtPayloadBytes = 92;

/// One UBX message.
struct UbxFrame {
  uint8_t msg_class = 0;
  uint8_t msg_id = 0;
  std::vector<uint8_t> payload;
};

/// The Fletcher-8 checksum (ck_a, ck_b) over `bytes` (class through the end of the payload).
std::pair<uint8_t, uint8_t> ubx_checksum(std::span<const uint8_t> bytes);

/// Serialises a frame with sync characters and checksum. Fails if the payload exceeds 65535 bytes.
Result<std::vector<uint8_t>> encode_ubx(uint8_t msg_class, uint8_t msg_id, std::span<const uint8_t> payload);

/// CFG-MSG (3-byte form): output `msg_class`/`msg_id` every `rate` navigation solutions on the port it
/// arrives on.
std::vector<uint8_t> encode_cfg_msg_rate(uint8_t msg_class, uint8_t msg_id, uint8_t rate);

/// Counters of a UbxParser.
struct UbxParserStats {
  uint64_t frames = 0;
  uint64_t checksum_errors = 0;
  uint64_t oversize = 0;       ///< length field above the parser's limit (treated as garbage)
  uint64_t skipped_bytes = 0;  ///< bytes outside any frame (SPI idle 0xFF, NMEA text, noise)
};

/// Incremental UBX stream parser.
class UbxParser {
 public:
  /// @param max_payload_bytes longest payload accepted; longer length fields count as garbage.
  explicit UbxParser(size_t max_payload_bytes = 1024) : max_payload_bytes_(max_payload_bytes) {}

  /// Appends stream bytes; complete valid frames become available from next_frame().
  void feed(std::span<const uint8_t> bytes);
  /// The oldest complete frame, or nullopt.
  std::optional<UbxFrame> next_frame();
  /// Counters.
  const UbxParserStats& stats() const { return stats_; }

 private:
  void scan();
  size_t max_payload_bytes_;
  std::vector<uint8_t> buffer_;
  std::deque<UbxFrame> frames_;
  UbxParserStats stats_;
};

/// NAV-PVT fix types.
enum class UbxFixType : uint8_t {
  kNoFix = 0,
  kDeadReckoning = 1,
  k2d = 2,
  k3d = 3,
  kGnssDeadReckoning = 4,
  kTimeOnly = 5
};

/// The fields of NAV-PVT (class 0x01, id 0x07, 92 bytes) this backend uses, in SI units.
struct NavPvt {
  uint32_t itow_ms = 0;  ///< GPS time of week of the solution
  uint16_t year = 0;
  uint8_t month = 0, day = 0, hour = 0, minute = 0, second = 0;
  uint8_t valid_flags = 0;  ///< bit 0 validDate, 1 validTime, 2 fullyResolved
  UbxFixType fix_type = UbxFixType::kNoFix;
  bool gnss_fix_ok = false;  ///< flags bit 0: within DOP and accuracy masks
  uint8_t satellites = 0;
  double longitude_deg = 0.0;  ///< from 1e-7 deg
  double latitude_deg = 0.0;
  double height_ellipsoid_m = 0.0;
  double height_msl_m = 0.0;
  double horizontal_accuracy_m = 0.0;
  double vertical_accuracy_m = 0.0;
  double velocity_north_mps = 0.0;
  double velocity_east_mps = 0.0;
  double velocity_down_mps = 0.0;
  double ground_speed_mps = 0.0;
  double heading_of_motion_deg = 0.0;  ///< clockwise from north, from 1e-5 deg
  double speed_accuracy_mps = 0.0;
  double heading_accuracy_deg = 0.0;
  double pdop = 0.0;  ///< from 0.01

  /// True when the position can be used: a 2D/3D (or GNSS+DR) fix flagged gnssFixOK.
  bool usable() const {
    return gnss_fix_ok && (fix_type == UbxFixType::k2d || fix_type == UbxFixType::k3d ||
                           fix_type == UbxFixType::kGnssDeadReckoning);
  }
};

/// Decodes a NAV-PVT frame. Fails if the class/id differ, the payload is not 92 bytes, or the position is off
/// the globe (|lat| > 90 or |lon| > 180 degrees: a corrupt frame whose checksum happened to pass).
Result<NavPvt> decode_nav_pvt(const UbxFrame& frame);

/// Takes every complete frame waiting in `parser` (SPI or UART receiver alike): the last NAV-PVT becomes
/// `latest`, and `nav_pvt` / `other_messages` count the frames. True if a NAV-PVT was decoded.
bool take_nav_pvt(UbxParser& parser, std::optional<NavPvt>& latest, uint64_t& nav_pvt,
                  uint64_t& other_messages);

}  // namespace flotilla::hal::navio2
