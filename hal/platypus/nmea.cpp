#include "hal/platypus/nmea.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

namespace flotilla::hal::platypus {
namespace {

std::string_view trim_eol(std::string_view s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == '\n')) s.remove_suffix(1);
  return s;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// Fields between '$' and '*', split on ','; field 0 is the address ("GPRMC").
std::vector<std::string_view> split_fields(std::string_view sentence) {
  sentence = trim_eol(sentence);
  const size_t star = sentence.rfind('*');
  std::string_view body =
      sentence.substr(1, star == std::string_view::npos ? std::string_view::npos : star - 1);
  std::vector<std::string_view> fields;
  size_t start = 0;
  for (;;) {
    const size_t comma = body.find(',', start);
    fields.push_back(
        body.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

// A finite decimal number: from_chars also reads "nan" and "inf", which no NMEA field holds (a NaN speed
// passed the "< 0" check and reached the fix).
bool to_double(std::string_view s, double& out) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(out);
}

bool to_int(std::string_view s, int& out) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// A latitude must say N or S and a longitude E or W: "14000,W" in a latitude's place is not 140 degrees of
// latitude, whatever parse_nmea_coordinate would make of it on its own.
Result<double> parse_axis(std::string_view value, std::string_view hemisphere, bool latitude) {
  const bool north_south = hemisphere == "N" || hemisphere == "S";
  const bool east_west = hemisphere == "E" || hemisphere == "W";
  if (latitude && east_west)
    return Result<double>::failure("hemisphere '" + std::string(hemisphere) + "' is not N or S");
  if (!latitude && north_south)
    return Result<double>::failure("hemisphere '" + std::string(hemisphere) + "' is not E or W");
  return parse_nmea_coordinate(value, hemisphere);
}

std::string bad_field(std::string_view type, const char* field, std::string_view value) {
  return std::string(type) + " " + field + " '" + std::string(value) + "' malformed";
}

}  // namespace

std::string_view nmea_sentence_type(std::string_view sentence) {
  if (sentence.size() < 6 || sentence[0] != '$') return {};
  return sentence.substr(3, 3);
}

Status verify_nmea_checksum(std::string_view sentence) {
  sentence = trim_eol(sentence);
  if (sentence.empty() || sentence[0] != '$') return Status::error("NMEA sentence does not start with '$'");
  const size_t star = sentence.rfind('*');
  if (star == std::string_view::npos || star + 3 != sentence.size()) {
    return Status::error("NMEA checksum missing (need '*hh' at the end)");
  }
  const int hi = hex_digit(sentence[star + 1]);
  const int lo = hex_digit(sentence[star + 2]);
  if (hi < 0 || lo < 0)
    return Status::error("NMEA checksum '" + std::string(sentence.substr(star + 1)) + "' not hex");
  unsigned computed = 0;
  for (size_t i = 1; i < star; ++i) computed ^= static_cast<unsigned char>(sentence[i]);
  const unsigned sent = static_cast<unsigned>(hi * 16 + lo);
  if (sent != computed) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "NMEA checksum %02X, computed %02X", sent, computed);
    return Status::error(buf);
  }
  return Status{};
}

Result<double> parse_nmea_coordinate(std::string_view value, std::string_view hemisphere) {
  using R = Result<double>;
  const bool lat = hemisphere == "N" || hemisphere == "S";
  const bool lon = hemisphere == "E" || hemisphere == "W";
  if (!lat && !lon) return R::failure("hemisphere '" + std::string(hemisphere) + "' is not N, S, E or W");
  const size_t dot = value.find('.');
  const size_t int_digits = dot == std::string_view::npos ? value.size() : dot;
  const size_t degree_digits = lat ? 2 : 3;
  if (int_digits != degree_digits + 2) {
    return R::failure("coordinate '" + std::string(value) + "' needs " + std::to_string(degree_digits) +
                      " degree digits and 2 minute digits");
  }
  int degrees = 0;
  double minutes = 0.0;
  if (!to_int(value.substr(0, degree_digits), degrees) || !to_double(value.substr(degree_digits), minutes) ||
      degrees < 0 || minutes < 0.0) {
    return R::failure("coordinate '" + std::string(value) + "' malformed");
  }
  if (minutes >= 60.0) return R::failure("coordinate '" + std::string(value) + "' minutes >= 60");
  double deg = degrees + minutes / 60.0;
  if (deg > (lat ? 90.0 : 180.0)) {
    return R::failure("coordinate '" + std::string(value) + "' exceeds " + (lat ? "90" : "180") + " degrees");
  }
  if (hemisphere == "S" || hemisphere == "W") deg = -deg;
  return R(deg);
}

Result<RmcSentence> parse_rmc(std::string_view sentence) {
  using R = Result<RmcSentence>;
  if (Status s = verify_nmea_checksum(sentence); !s.ok()) return R::failure(s.message());
  if (nmea_sentence_type(sentence) != "RMC") return R::failure("not an RMC sentence");
  const auto f = split_fields(sentence);
  if (f.size() < 10)
    return R::failure("RMC has " + std::to_string(f.size() - 1) + " fields, needs at least 9");
  RmcSentence rmc;
  rmc.utc_time = std::string(f[1]);
  if (f[2] != "A" && f[2] != "V") return R::failure(bad_field("RMC", "status", f[2]));
  rmc.valid = f[2] == "A";
  if (!rmc.valid) return R(std::move(rmc));  // a void fix may have empty fields
  auto lat = parse_axis(f[3], f[4], true);
  if (!lat.ok()) return R::failure("RMC latitude: " + lat.error());
  auto lon = parse_axis(f[5], f[6], false);
  if (!lon.ok()) return R::failure("RMC longitude: " + lon.error());
  rmc.latitude_deg = lat.value();
  rmc.longitude_deg = lon.value();
  double knots = 0.0;
  if (!f[7].empty() && (!to_double(f[7], knots) || knots < 0.0))
    return R::failure(bad_field("RMC", "speed", f[7]));
  rmc.speed_mps = knots * kMetresPerSecondPerKnot;
  if (!f[8].empty()) {
    double course = 0.0;
    if (!to_double(f[8], course) || course < 0.0 || course > 360.0)
      return R::failure(bad_field("RMC", "course", f[8]));
    rmc.course_deg = course;
  }
  return R(std::move(rmc));
}

Result<GgaSentence> parse_gga(std::string_view sentence) {
  using R = Result<GgaSentence>;
  if (Status s = verify_nmea_checksum(sentence); !s.ok()) return R::failure(s.message());
  if (nmea_sentence_type(sentence) != "GGA") return R::failure("not a GGA sentence");
  const auto f = split_fields(sentence);
  if (f.size() < 10)
    return R::failure("GGA has " + std::to_string(f.size() - 1) + " fields, needs at least 9");
  GgaSentence gga;
  gga.utc_time = std::string(f[1]);
  if (!to_int(f[6], gga.fix_quality) || gga.fix_quality < 0 || gga.fix_quality > 9) {
    return R::failure(bad_field("GGA", "fix quality", f[6]));
  }
  if (gga.fix_quality == 0) return R(std::move(gga));  // no fix: position fields may be empty
  auto lat = parse_axis(f[2], f[3], true);
  if (!lat.ok()) return R::failure("GGA latitude: " + lat.error());
  auto lon = parse_axis(f[4], f[5], false);
  if (!lon.ok()) return R::failure("GGA longitude: " + lon.error());
  gga.latitude_deg = lat.value();
  gga.longitude_deg = lon.value();
  if (!f[7].empty() && (!to_int(f[7], gga.satellites) || gga.satellites < 0))
    return R::failure(bad_field("GGA", "satellites", f[7]));
  if (!f[8].empty() && (!to_double(f[8], gga.hdop) || gga.hdop < 0.0))
    return R::failure(bad_field("GGA", "hdop", f[8]));
  if (!f[9].empty() && !to_double(f[9], gga.altitude_msl_m))
    return R::failure(bad_field("GGA", "altitude", f[9]));
  return R(std::move(gga));
}

}  // namespace flotilla::hal::platypus
