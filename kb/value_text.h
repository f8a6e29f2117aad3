// The text form of knowledge values, as the shell (docs/SHELL.md) prints and parses them.
//
//   int64      42, -7
//   double     1.5, 2.0, 1e+300, inf, -inf, nan   (always with '.', 'e', "inf" or "nan", so it re-parses as
//   double) string     "text" with the escapes \" \\ \n \r \t and \xHH for other control bytes int64[]
//   [1,2,3] double[]   [1.5,2.0]   (an array with any double element is double[]; the empty array [] parses
//   as double[])
#pragma once

#include <string>
#include <string_view>

#include "kb/status.h"
#include "kb/value.h"

namespace flotilla::kb {

/// The text form of `v`: one line, no newline; parse_value() gives back the same value (an empty int64[]
/// comes back as an empty double[]). A tombstone prints as `<deleted>`, which does not parse.
/// @see parse_value
std::string format_value(const Value& v);

/// `text` as messages quote it: its first 64 bytes (then "...") as a string value (double quotes, escapes
/// \" \\ \n \r \t and \xHH for other control bytes), so no raw control byte reaches a terminal.
std::string quote_text(std::string_view text);

/// Parses one value in the forms of format_value(); surrounding spaces and spaces after '[' or ',' are
/// allowed. On error `out` is unchanged and the message quotes the text and names the problem, e.g.
/// `value "[1,x]": element 2 is not a number`.
/// @see format_value
[[nodiscard]] Status parse_value(std::string_view text, Value& out);

}  // namespace flotilla::kb
