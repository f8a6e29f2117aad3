// Recomputes each message's DSDL data type signature from its DSDL definition, so a kSignature constant and
// the field layout its codec implements cannot drift apart unnoticed. The signature (UAVCAN v0) is the
// CRC-64-WE of the normalised definition (full name, then one "cast type name" line per field, constants
// left out), extended for each nested type with that type's signature and the running value.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "hal/dronecan/actuator_array_command.h"
#include "hal/dronecan/esc_raw_command.h"
#include "hal/dronecan/esc_status.h"
#include "hal/dronecan/gnss_fix2.h"
#include "hal/dronecan/node_status.h"

namespace flotilla::hal::dronecan {
namespace {

// CRC-64-WE: poly 0x42F0E1EBA9EA3693, init and final xor all ones, not reflected.
class Crc64We {
 public:
  Crc64We() = default;
  // Continues from an earlier CRC value.
  explicit Crc64We(uint64_t extend_from) : crc_(extend_from ^ kMask) {}
  void add(uint8_t byte) {
    crc_ ^= static_cast<uint64_t>(byte) << 56;
    for (int i = 0; i < 8; ++i) crc_ = (crc_ & (1ull << 63)) ? (crc_ << 1) ^ kPoly : crc_ << 1;
  }
  void add(const std::string& text) {
    for (char c : text) add(static_cast<uint8_t>(c));
  }
  void add_le(uint64_t v) {
    for (int i = 0; i < 8; ++i) add(static_cast<uint8_t>(v >> (8 * i)));
  }
  uint64_t value() const { return crc_ ^ kMask; }

 private:
  static constexpr uint64_t kMask = ~0ull;
  static constexpr uint64_t kPoly = 0x42F0E1EBA9EA3693ull;
  uint64_t crc_ = kMask;
};

// One field line of the normalised definition, with the signature of its (element) type if compound.
struct Field {
  std::string definition;  // e.g. "saturated uint32 uptime_sec", "void13"
  uint64_t nested = 0;     // 0 for primitive and void fields
};

uint64_t signature(const std::string& full_name, const std::vector<Field>& fields) {
  std::string text = full_name;
  for (const Field& f : fields) text += "\n" + f.definition;
  Crc64We crc;
  crc.add(text);
  Crc64We sig(crc.value());
  for (const Field& f : fields) {
    if (f.nested == 0) continue;
    const uint64_t running = sig.value();
    sig.add_le(f.nested);
    sig.add_le(running);
  }
  return sig.value();
}

const uint64_t kTimestamp = signature("uavcan.Timestamp", {{"truncated uint56 usec"}});

// Tests that NodeStatus's constant matches uint32 uptime | uint2 health | uint3 mode | uint3 sub_mode |
// uint16.
TEST(DsdlSignature, NodeStatus) {
  EXPECT_EQ(signature("uavcan.protocol.NodeStatus", {{"saturated uint32 uptime_sec"},
                                                     {"saturated uint2 health"},
                                                     {"saturated uint3 mode"},
                                                     {"saturated uint3 sub_mode"},
                                                     {"saturated uint16 vendor_specific_status_code"}}),
            NodeStatus::kSignature);
}

// Tests that RawCommand's constant matches int14[<=20] cmd.
TEST(DsdlSignature, EscRawCommand) {
  EXPECT_EQ(signature("uavcan.equipment.esc.RawCommand", {{"saturated int14[<=20] cmd"}}),
            EscRawCommand::kSignature);
}

// Tests that ArrayCommand's constant matches Command[<=15], Command = uint8 | uint8 | float16.
TEST(DsdlSignature, ActuatorArrayCommand) {
  const uint64_t command =
      signature("uavcan.equipment.actuator.Command", {{"saturated uint8 actuator_id"},
                                                      {"saturated uint8 command_type"},
                                                      {"saturated float16 command_value"}});
  EXPECT_EQ(signature("uavcan.equipment.actuator.ArrayCommand",
                      {{"uavcan.equipment.actuator.Command[<=15] commands", command}}),
            ActuatorArrayCommand::kSignature);
}

// Tests that esc.Status's constant matches uint32 | float16 x3 | int18 rpm | uint7 | uint5.
TEST(DsdlSignature, EscStatus) {
  EXPECT_EQ(signature("uavcan.equipment.esc.Status", {{"saturated uint32 error_count"},
                                                      {"saturated float16 voltage"},
                                                      {"saturated float16 current"},
                                                      {"saturated float16 temperature"},
                                                      {"saturated int18 rpm"},
                                                      {"saturated uint7 power_rating_pct"},
                                                      {"saturated uint5 esc_index"}}),
            EscStatus::kSignature);
}

// Tests that Fix2's constant matches the layout gnss_fix2.h implements, ECEFPositionVelocity included
// (velocity, position, void6, covariance): an element laid out otherwise gives another signature.
TEST(DsdlSignature, GnssFix2WithEcefPositionVelocity) {
  const uint64_t ecef =
      signature("uavcan.equipment.gnss.ECEFPositionVelocity", {{"saturated float32[3] velocity_xyz"},
                                                               {"saturated int36[3] position_xyz_mm"},
                                                               {"void6"},
                                                               {"saturated float16[<=36] covariance"}});
  EXPECT_EQ(signature("uavcan.equipment.gnss.Fix2",
                      {{"uavcan.Timestamp timestamp", kTimestamp},
                       {"uavcan.Timestamp gnss_timestamp", kTimestamp},
                       {"saturated uint3 gnss_time_standard"},
                       {"void13"},
                       {"saturated uint8 num_leap_seconds"},
                       {"saturated int37 longitude_deg_1e8"},
                       {"saturated int37 latitude_deg_1e8"},
                       {"saturated int27 height_ellipsoid_mm"},
                       {"saturated int27 height_msl_mm"},
                       {"saturated float32[3] ned_velocity"},
                       {"saturated uint6 sats_used"},
                       {"saturated uint2 status"},
                       {"saturated uint4 mode"},
                       {"saturated uint6 sub_mode"},
                       {"saturated float16[<=36] covariance"},
                       {"saturated float16 pdop"},
                       {"uavcan.equipment.gnss.ECEFPositionVelocity[<=1] ecef_position_velocity", ecef}}),
            GnssFix2::kSignature);
}

}  // namespace
}  // namespace flotilla::hal::dronecan
