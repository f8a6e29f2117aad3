// uavcan.equipment.gnss.Fix2 (id 1063): a GNSS solution with uncertainty.
//   uint56 timestamp_usec | uint56 gnss_timestamp_usec | uint3 gnss_time_standard | void13 | uint8
//   num_leap_seconds | int37 longitude_deg_1e8 | int37 latitude_deg_1e8 | int27 height_ellipsoid_mm | int27
//   height_msl_mm | float32[3] ned_velocity | uint6 sats_used | uint2 status | uint4 mode | uint6 sub_mode |
//   float16[<=36] covariance (6-bit length) | float16 pdop | ECEFPositionVelocity[<=1] (last field, tail
//   array optimisation: no length, the element count comes from the payload length). The element itself is
//   not the last field of the top-level type, so its own array keeps its length prefix:
//       float32[3] velocity_xyz | int36[3] position_xyz_mm | void6 | float16[<=36] covariance (6-bit length)
// The data type signature 0xCA41E7000F37435F is the CRC-64-WE of exactly this layout (see
// tests/dronecan/dsdl_signature_test.cpp); an ECEF element laid out otherwise would not match it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "hal/result.h"
#include "kb/status.h"

namespace flotilla::hal::dronecan {

/// uavcan.equipment.gnss.ECEFPositionVelocity.
struct EcefPositionVelocity {
  static constexpr size_t kMaxCovariance = 36;  ///< covariance capacity

  std::array<float, 3> velocity_xyz_mps{};   ///< float32 each, metres per second
  std::array<int64_t, 3> position_xyz_mm{};  ///< int36 each, millimetres
  std::vector<float> covariance;             ///< up to 36, float16 on the wire

  bool operator==(const EcefPositionVelocity&) const = default;
};

/// One Fix2 message.
struct GnssFix2 {
  static constexpr uint16_t kDataTypeId = 1063;                  ///< default data type id
  static constexpr uint64_t kSignature = 0xCA41E7000F37435Full;  ///< DSDL data type signature
  static constexpr size_t kMaxCovariance = 36;                   ///< covariance capacity

  enum Status : uint8_t { kNoFix = 0, kTimeOnly = 1, k2dFix = 2, k3dFix = 3 };

  uint64_t timestamp_us = 0;       ///< network-synchronised time, 0 if unknown (56 bits)
  uint64_t gnss_timestamp_us = 0;  ///< GNSS time (56 bits)
  uint8_t gnss_time_standard = 0;  ///< 0 none, 1 TAI, 2 UTC, 3 GPS
  uint8_t num_leap_seconds = 0;
  int64_t longitude_deg_1e8 = 0;            ///< degrees * 1e8 (int37)
  int64_t latitude_deg_1e8 = 0;             ///< degrees * 1e8 (int37)
  int32_t height_ellipsoid_mm = 0;          ///< int27
  int32_t height_msl_mm = 0;                ///< int27
  std::array<float, 3> ned_velocity_mps{};  ///< north, east, down
  uint8_t sats_used = 0;                    ///< 0..63
  uint8_t status = kNoFix;                  ///< 0..3
  uint8_t mode = 0;                         ///< 0..15 (0 single, 1 DGPS, 2 RTK, 3 PPP)
  uint8_t sub_mode = 0;                     ///< 0..63
  std::vector<float> covariance;            ///< up to 36, float16 on the wire
  float pdop = 0.0f;                        ///< float16 on the wire
  std::optional<EcefPositionVelocity> ecef;

  /// Latitude in degrees.
  double latitude_deg() const { return static_cast<double>(latitude_deg_1e8) * 1e-8; }
  /// Longitude in degrees.
  double longitude_deg() const { return static_cast<double>(longitude_deg_1e8) * 1e-8; }

  bool operator==(const GnssFix2&) const = default;
};

/// Serialises `msg` (50..221 bytes, so always multi-frame). Fails, naming the field, when a value exceeds
/// its bit width (e.g. "sats_used 70 exceeds uint6") or a covariance has more than 36 entries.
Result<std::vector<uint8_t>> encode(const GnssFix2& msg);
/// Parses a Fix2 payload. Fails on truncation (naming the field), an ECEF element cut short, or trailing
/// bits after at most one ECEF element.
Result<GnssFix2> decode_gnss_fix2(std::span<const uint8_t> payload);

}  // namespace flotilla::hal::dronecan
