#include "hal/dronecan/gnss_fix2.h"

#include <string>

#include "hal/dronecan/bit_stream.h"

namespace flotilla::hal::dronecan {
namespace {

// An ECEFPositionVelocity element with an empty covariance: velocity, position, void6, 6-bit length.
constexpr unsigned kEcefMinBits = 32 * 3 + 36 * 3 + 6 + 6;

bool fits_unsigned(uint64_t v, unsigned bits) {
  return v < (uint64_t{1} << bits);
}
bool fits_signed(int64_t v, unsigned bits) {
  const int64_t limit = int64_t{1} << (bits - 1);
  return v >= -limit && v < limit;
}

std::string exceeds(const char* field, long long value, unsigned bits, bool is_signed) {
  return std::string(field) + " " + std::to_string(value) + " exceeds " + (is_signed ? "int" : "uint") +
         std::to_string(bits);
}

}  // namespace

Result<std::vector<uint8_t>> encode(const GnssFix2& m) {
  using R = Result<std::vector<uint8_t>>;
  struct U {
    const char* name;
    uint64_t value;
    unsigned bits;
  };
  for (const U& u : {U{"timestamp_us", m.timestamp_us, 56}, U{"gnss_timestamp_us", m.gnss_timestamp_us, 56},
                     U{"gnss_time_standard", m.gnss_time_standard, 3}, U{"sats_used", m.sats_used, 6},
                     U{"status", m.status, 2}, U{"mode", m.mode, 4}, U{"sub_mode", m.sub_mode, 6}}) {
    if (!fits_unsigned(u.value, u.bits))
      return R::failure(exceeds(u.name, static_cast<long long>(u.value), u.bits, false));
  }
  struct S {
    const char* name;
    int64_t value;
    unsigned bits;
  };
  for (const S& s :
       {S{"longitude_deg_1e8", m.longitude_deg_1e8, 37}, S{"latitude_deg_1e8", m.latitude_deg_1e8, 37},
        S{"height_ellipsoid_mm", m.height_ellipsoid_mm, 27}, S{"height_msl_mm", m.height_msl_mm, 27}}) {
    if (!fits_signed(s.value, s.bits))
      return R::failure(exceeds(s.name, static_cast<long long>(s.value), s.bits, true));
  }
  if (m.covariance.size() > GnssFix2::kMaxCovariance) {
    return R::failure("covariance length " + std::to_string(m.covariance.size()) + " exceeds 36");
  }
  if (m.ecef) {
    for (int64_t p : m.ecef->position_xyz_mm) {
      if (!fits_signed(p, 36))
        return R::failure(exceeds("ecef.position_xyz_mm", static_cast<long long>(p), 36, true));
    }
    if (m.ecef->covariance.size() > EcefPositionVelocity::kMaxCovariance) {
      return R::failure("ecef.covariance length " + std::to_string(m.ecef->covariance.size()) +
                        " exceeds 36");
    }
  }
  BitWriter w;
  w.write_unsigned(m.timestamp_us, 56);
  w.write_unsigned(m.gnss_timestamp_us, 56);
  w.write_unsigned(m.gnss_time_standard, 3);
  w.write_void(13);
  w.write_unsigned(m.num_leap_seconds, 8);
  w.write_signed(m.longitude_deg_1e8, 37);
  w.write_signed(m.latitude_deg_1e8, 37);
  w.write_signed(m.height_ellipsoid_mm, 27);
  w.write_signed(m.height_msl_mm, 27);
  for (float v : m.ned_velocity_mps) w.write_float32(v);
  w.write_unsigned(m.sats_used, 6);
  w.write_unsigned(m.status, 2);
  w.write_unsigned(m.mode, 4);
  w.write_unsigned(m.sub_mode, 6);
  w.write_unsigned(m.covariance.size(), 6);
  for (float c : m.covariance) w.write_float16(c);
  w.write_float16(m.pdop);
  if (m.ecef) {  // the tail array's only element: no count before it, but its covariance keeps its length
    for (float v : m.ecef->velocity_xyz_mps) w.write_float32(v);
    for (int64_t p : m.ecef->position_xyz_mm) w.write_signed(p, 36);
    w.write_void(6);
    w.write_unsigned(m.ecef->covariance.size(), 6);
    for (float c : m.ecef->covariance) w.write_float16(c);
  }
  return R(w.bytes());
}

Result<GnssFix2> decode_gnss_fix2(std::span<const uint8_t> payload) {
  using R = Result<GnssFix2>;
  BitReader r(payload);
  GnssFix2 m;
  const char* field = nullptr;
  auto u = [&](const char* name, unsigned bits) -> uint64_t {
    auto v = r.read_unsigned(bits);
    if (!v && !field) field = name;
    return v.value_or(0);
  };
  auto s = [&](const char* name, unsigned bits) -> int64_t {
    auto v = r.read_signed(bits);
    if (!v && !field) field = name;
    return v.value_or(0);
  };
  auto f32 = [&](const char* name) -> float {
    auto v = r.read_float32();
    if (!v && !field) field = name;
    return v.value_or(0.0f);
  };
  auto f16 = [&](const char* name) -> float {
    auto v = r.read_float16();
    if (!v && !field) field = name;
    return v.value_or(0.0f);
  };
  m.timestamp_us = u("timestamp", 56);
  m.gnss_timestamp_us = u("gnss_timestamp", 56);
  m.gnss_time_standard = static_cast<uint8_t>(u("gnss_time_standard", 3));
  if (!r.skip(13) && !field) field = "void13";
  m.num_leap_seconds = static_cast<uint8_t>(u("num_leap_seconds", 8));
  m.longitude_deg_1e8 = s("longitude_deg_1e8", 37);
  m.latitude_deg_1e8 = s("latitude_deg_1e8", 37);
  m.height_ellipsoid_mm = static_cast<int32_t>(s("height_ellipsoid_mm", 27));
  m.height_msl_mm = static_cast<int32_t>(s("height_msl_mm", 27));
  for (float& v : m.ned_velocity_mps) v = f32("ned_velocity");
  m.sats_used = static_cast<uint8_t>(u("sats_used", 6));
  m.status = static_cast<uint8_t>(u("status", 2));
  m.mode = static_cast<uint8_t>(u("mode", 4));
  m.sub_mode = static_cast<uint8_t>(u("sub_mode", 6));
  const uint64_t n_cov = u("covariance length", 6);
  if (!field && n_cov > GnssFix2::kMaxCovariance) {
    return R::failure("Fix2 covariance length " + std::to_string(n_cov) + " exceeds 36");
  }
  for (uint64_t i = 0; i < n_cov && !field; ++i) m.covariance.push_back(f16("covariance"));
  m.pdop = f16("pdop");
  if (field)
    return R::failure(std::string("Fix2 truncated at ") + field + " (length " +
                      std::to_string(payload.size()) + ")");
  if (r.bits_remaining() >= 8) {  // the tail array holds an element
    if (r.bits_remaining() < kEcefMinBits) {
      return R::failure("Fix2 ECEF element truncated (" + std::to_string(r.bits_remaining()) +
                        " bits, needs " + std::to_string(kEcefMinBits) + ")");
    }
    EcefPositionVelocity e;
    for (float& v : e.velocity_xyz_mps) v = f32("ecef.velocity_xyz");
    for (int64_t& p : e.position_xyz_mm) p = s("ecef.position_xyz_mm", 36);
    r.skip(6);
    const uint64_t n_ecef_cov = u("ecef.covariance length", 6);
    if (n_ecef_cov > EcefPositionVelocity::kMaxCovariance) {
      return R::failure("Fix2 ecef.covariance length " + std::to_string(n_ecef_cov) + " exceeds 36");
    }
    for (uint64_t i = 0; i < n_ecef_cov && !field; ++i) e.covariance.push_back(f16("ecef.covariance"));
    if (field) {
      return R::failure(std::string("Fix2 truncated at ") + field + " (length " +
                        std::to_string(payload.size()) + ")");
    }
    m.ecef = std::move(e);
  }
  if (r.bits_remaining() >= 8) {
    return R::failure("Fix2 has " + std::to_string(r.bits_remaining()) +
                      " trailing bits (at most 1 ECEF element)");
  }
  return R(std::move(m));
}

}  // namespace flotilla::hal::dronecan
