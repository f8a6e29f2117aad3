// The key=value text format shared by flotillad's config and the verification scenarios: `#` comment lines,
// blank lines, whitespace trimmed around keys and values.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "kb/status.h"

namespace flotilla::daemon {

/// Called for each key=value line; `where` is "FILE:LINE". Return an error to have it reported.
using KeyValueSink =
    std::function<Status(std::string_view key, std::string_view value, std::string_view where)>;

/// Parses `text` line by line. Each bad line (no '=', or refused by `sink`) adds "WHERE:LINE: reason" to
/// `errors`.
void parse_key_value_text(std::string_view text, std::string_view where, const KeyValueSink& sink,
                          std::vector<std::string>& errors);

/// Reads a whole file; an unreadable file is one error naming it.
[[nodiscard]] Status read_text_file(const std::string& path, std::string& out);

/// Trims ASCII whitespace from both ends.
std::string_view trim(std::string_view s);

}  // namespace flotilla::daemon
