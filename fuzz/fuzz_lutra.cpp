// Feeds an arbitrary serial byte stream to the Lutra e-board path: LineSplitter (fed in chunks of the size
// the first byte sets), decode_report on each line and LutraTelemetry on each report, as LutraLink does. The
// next 16 bytes are two doubles given to the command encoders.
// Invariants: lines carry no terminator or NUL and respect the length limit; a decoded report names a
// channel >= 0; the telemetry only ever holds a finite battery voltage, a heading in [0, 360) and a fix on
// the globe with a finite speed; an encoded command is one line under kMaxCommandLineBytes with finite
// setpoints in -1..1.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "fuzz/fuzz_input.h"
#include "hal/platypus/line_splitter.h"
#include "hal/platypus/lutra_codec.h"
#include "hal/platypus/lutra_telemetry.h"

namespace {

using namespace flotilla::hal::platypus;

constexpr size_t kMaxLine = 512;

double take_double(flotilla::fuzz::FuzzInput& in) {
  const uint64_t bits = in.take_uint(8);
  double d = 0;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

void check_command(const std::string& line, const char* format) {
  FLOTILLA_FUZZ_CHECK(line.size() < kMaxCommandLineBytes && !line.empty() && line.back() == '\n');
  FLOTILLA_FUZZ_CHECK(line.find('\n') == line.size() - 1);
  double a = 2, b = 2;
  FLOTILLA_FUZZ_CHECK(std::sscanf(line.c_str(), format, &a, &b) == 2);
  FLOTILLA_FUZZ_CHECK(std::isfinite(a) && std::isfinite(b) && std::fabs(a) <= 1.0 && std::fabs(b) <= 1.0);
}

void check_telemetry(const LutraTelemetry& t) {
  if (t.battery_v()) FLOTILLA_FUZZ_CHECK(std::isfinite(*t.battery_v()));
  if (t.heading_deg()) FLOTILLA_FUZZ_CHECK(*t.heading_deg() >= 0.0 && *t.heading_deg() < 360.0);
  if (const auto& fix = t.fix()) {
    FLOTILLA_FUZZ_CHECK(std::fabs(fix->latitude_deg) <= 90.0 && std::fabs(fix->longitude_deg) <= 180.0);
    FLOTILLA_FUZZ_CHECK(std::isfinite(fix->speed_mps) && fix->speed_mps >= 0.0);
    if (fix->course_deg) FLOTILLA_FUZZ_CHECK(*fix->course_deg >= 0.0 && *fix->course_deg <= 360.0);
  }
  FLOTILLA_FUZZ_CHECK(t.fix_quality() >= 0 && t.fix_quality() <= 9);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  flotilla::fuzz::FuzzInput in(data, size);
  const size_t chunk = 1 + in.take_byte() % 32;
  const double x = take_double(in), y = take_double(in);
  check_command(encode_thrust_rudder(x, y), "{\"m0\":{\"v\":%lf},\"s0\":{\"p\":%lf}}");
  check_command(encode_differential(x, y), "{\"m0\":{\"v\":%lf},\"m1\":{\"v\":%lf}}");

  const std::string_view stream = in.rest_text();
  LineSplitter splitter(kMaxLine);
  LutraTelemetry telemetry;
  double now_s = 0;
  for (size_t at = 0; at < stream.size(); at += chunk) {
    const std::string_view piece = stream.substr(at, chunk);
    splitter.feed(std::span<const char>(piece.data(), piece.size()));
    FLOTILLA_FUZZ_CHECK(splitter.partial_bytes() <= kMaxLine);
    while (auto line = splitter.next_line()) {
      FLOTILLA_FUZZ_CHECK(line->size() <= kMaxLine);
      FLOTILLA_FUZZ_CHECK(line->find('\n') == std::string::npos && line->find('\0') == std::string::npos);
      const auto report = decode_report(*line);
      if (!report.ok()) continue;
      FLOTILLA_FUZZ_CHECK(report.value().channel >= 0);
      telemetry.apply(report.value(), now_s += 0.1);
      check_telemetry(telemetry);
    }
  }
  return 0;
}
