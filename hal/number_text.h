// Locale-independent number <-> text helpers for config values ("lat,lon,alt", "vx,vy", "0.5").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace flotilla::hal {

/// Parses a finite decimal number, allowing surrounding spaces and a leading '+' directly before a digit or
/// '.'; nullopt otherwise (also for "+ 6" and "+-5").
std::optional<double> parse_finite_double(std::string_view text);

/// Parses a whole number in the grammar of parse_finite_double() ("42", "-7", "1e3", "4.2e4"). Plain digits
/// cover the whole int64 range exactly; other forms must be within +-2^53 (exact in a double). nullopt for a
/// fraction, an out-of-range value or anything else.
std::optional<int64_t> parse_whole_number(std::string_view text);

/// Parses plain decimal digits as an unsigned 64-bit number (a trial index, a seed): no sign, no spaces, no
/// exponent; nullopt for anything else and for a value past 2^64 - 1.
std::optional<uint64_t> parse_unsigned(std::string_view text);

/// The shortest text that parses back to exactly `value` (e.g. "0.1", "-181", "1e+300").
std::string format_double(double value);

/// Splits on `separator`, keeping empty fields ("1,,2" gives three fields, "" gives one empty field).
std::vector<std::string_view> split_fields(std::string_view text, char separator);

}  // namespace flotilla::hal
