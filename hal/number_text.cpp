#include "hal/number_text.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace flotilla::hal {

namespace {

std::string_view trim_blanks(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Drops one leading '+'; false if what follows it does not start a number ("+ 6", "+-5", "+").
bool drop_plus(std::string_view& s) {
  if (s.empty() || s.front() != '+') return true;
  s.remove_prefix(1);
  return !s.empty() && ((s.front() >= '0' && s.front() <= '9') || s.front() == '.');
}

}  // namespace

std::optional<double> parse_finite_double(std::string_view s) {
  s = trim_blanks(s);
  if (!drop_plus(s) || s.empty()) return std::nullopt;
  double v = 0.0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<uint64_t> parse_unsigned(std::string_view text) {
  uint64_t value = 0;
  const char* end = text.data() + text.size();
  if (text.empty() || text.front() < '0' || text.front() > '9') return std::nullopt;
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

std::optional<int64_t> parse_whole_number(std::string_view text) {
  // The grammar is parse_finite_double()'s: the same trimming and '+' rule, then plain digits exactly.
  const std::string_view trimmed = trim_blanks(text);
  std::string_view s = trimmed;
  if (!drop_plus(s) || s.empty()) return std::nullopt;
  int64_t whole = 0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), whole);
  if (ec == std::errc() && ptr == s.data() + s.size()) return whole;
  if (ec == std::errc::result_out_of_range) return std::nullopt;  // plain digits beyond int64
  const std::optional<double> v = parse_finite_double(trimmed);
  constexpr double kExact = 9007199254740992.0;  // 2^53
  if (!v || std::floor(*v) != *v || std::fabs(*v) > kExact) return std::nullopt;
  return static_cast<int64_t>(*v);
}

std::string format_double(double value) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), value);
  if (ec != std::errc()) return "?";
  return std::string(buf, end);
}

std::vector<std::string_view> split_fields(std::string_view text, char separator) {
  std::vector<std::string_view> fields;
  while (true) {
    const size_t at = text.find(separator);
    fields.push_back(text.substr(0, at));
    if (at == std::string_view::npos) return fields;
    text.remove_prefix(at + 1);
  }
}

}  // namespace flotilla::hal
