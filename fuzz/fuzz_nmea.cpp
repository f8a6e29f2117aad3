// Feeds arbitrary sentences to the NMEA 0183 parsers the Lutra backend uses (parse_rmc, parse_gga,
// verify_nmea_checksum, parse_nmea_coordinate). The first byte's bit 0 set means the sentence's "*hh" is
// replaced by its correct checksum first, so the field parsers behind the checksum are explored too.
// Invariants: a parsed sentence passed its checksum; a valid RMC fix has a position on the globe, a finite
// speed >= 0 and, when sent, a course in [0, 360]; a GGA fix has quality 0..9 and, with a fix, a position on
// the globe, satellites >= 0, a finite hdop >= 0 and a finite altitude.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "fuzz/fuzz_input.h"
#include "hal/platypus/nmea.h"

namespace {

using namespace flotilla::hal::platypus;

bool on_globe(double lat, double lon) {
  return std::isfinite(lat) && std::isfinite(lon) && std::fabs(lat) <= 90.0 && std::fabs(lon) <= 180.0;
}

// `s` with everything from its last '*' replaced by the correct "*hh" (appended when there is none).
std::string with_checksum(std::string_view s) {
  const size_t star = s.rfind('*');
  std::string body(s.substr(0, star));
  unsigned x = 0;
  for (size_t i = 1; i < body.size(); ++i) x ^= static_cast<unsigned char>(body[i]);
  char tail[8];
  std::snprintf(tail, sizeof tail, "*%02X", x);
  return body + tail;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  flotilla::fuzz::FuzzInput in(data, size);
  const bool fix_checksum = (in.take_byte() & 1u) != 0;
  const std::string_view raw = in.rest_text();
  const std::string sentence = fix_checksum ? with_checksum(raw) : std::string(raw);

  const bool checksum_ok = verify_nmea_checksum(sentence).ok();
  const auto rmc = parse_rmc(sentence);
  if (rmc.ok()) {
    FLOTILLA_FUZZ_CHECK(checksum_ok && nmea_sentence_type(sentence) == "RMC");
    const RmcSentence& r = rmc.value();
    if (r.valid) {
      FLOTILLA_FUZZ_CHECK(on_globe(r.latitude_deg, r.longitude_deg));
      FLOTILLA_FUZZ_CHECK(std::isfinite(r.speed_mps) && r.speed_mps >= 0.0);
      if (r.course_deg) FLOTILLA_FUZZ_CHECK(*r.course_deg >= 0.0 && *r.course_deg <= 360.0);
    }
  }
  const auto gga = parse_gga(sentence);
  if (gga.ok()) {
    FLOTILLA_FUZZ_CHECK(checksum_ok && nmea_sentence_type(sentence) == "GGA");
    const GgaSentence& g = gga.value();
    FLOTILLA_FUZZ_CHECK(g.fix_quality >= 0 && g.fix_quality <= 9);
    if (g.fix_quality != 0) {
      FLOTILLA_FUZZ_CHECK(on_globe(g.latitude_deg, g.longitude_deg));
      FLOTILLA_FUZZ_CHECK(g.satellites >= 0);
      FLOTILLA_FUZZ_CHECK(std::isfinite(g.hdop) && g.hdop >= 0.0);
      FLOTILLA_FUZZ_CHECK(std::isfinite(g.altitude_msl_m));
    }
  }
  // The coordinate parser on its own: the text up to the first ',' with each hemisphere.
  const std::string_view coord = std::string_view(raw).substr(0, raw.find(','));
  for (const char* h : {"N", "S", "E", "W"}) {
    const auto deg = parse_nmea_coordinate(coord, h);
    if (deg.ok()) {
      const double limit = (h[0] == 'N' || h[0] == 'S') ? 90.0 : 180.0;
      FLOTILLA_FUZZ_CHECK(std::isfinite(deg.value()) && std::fabs(deg.value()) <= limit);
    }
  }
  return 0;
}
