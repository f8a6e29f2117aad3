// The Platypus Lutra e-board's JSON line protocol (one object per line over serial, 115200 baud).
//
// Commands (each line well under 200 bytes, streamed at about 10 Hz or the board fails safe):
//   thrust + rudder: {"m0":{"v":t},"s0":{"p":r}}     t, r in -1..1
//   differential:    {"m0":{"v":l},"m1":{"v":r}}     l, r in -1..1
//   arm the ESCs:    {"e":{"cmd":"arm"}}
// Reports: {"sN":{"type":"gps","data":"$GPRMC,..."}}, {"sN":{"type":"battery","data":"12.345 0.0 0"}} (volts
// first), {"sN":{"type":"imu","data":"273.5"}} (heading in degrees); the board also prints non-JSON debug
// lines.
#pragma once

#include <string>
#include <string_view>

#include "hal/result.h"
#include "kb/status.h"

namespace flotilla::hal::platypus {

/// Longest command line the board accepts, bytes including the newline.
inline constexpr size_t kMaxCommandLineBytes = 200;

/// `{"m0":{"v":t},"s0":{"p":r}}\n`; thrust and rudder are clamped to -1..1, NaN becomes 0 (safe).
std::string encode_thrust_rudder(double thrust, double rudder);

/// `{"m0":{"v":l},"m1":{"v":r}}\n`; each motor clamped to -1..1, NaN becomes 0.
std::string encode_differential(double left, double right);

/// `{"e":{"cmd":"arm"}}\n`.
std::string encode_arm();

/// One sensor report line.
struct SensorReport {
  int channel = 0;   ///< N of "sN"
  std::string type;  ///< "gps", "battery", "imu", ... as sent
  std::string data;  ///< the data string (numbers are kept as their JSON text)
};

/// Decodes one report line (trailing CR/LF ignored). Fails on non-JSON text, a JSON value that is not
/// {"sN":{"type":...,"data":...}}, or a channel N that is not plain decimal digits, naming what is missing.
Result<SensorReport> decode_report(std::string_view line);

}  // namespace flotilla::hal::platypus
