#include "kb/value_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

namespace flotilla::kb {
namespace {

// Longest piece of the offending text quoted in an error message.
constexpr size_t kMaxQuotedBytes = 64;

void append_double(std::string& out, double d) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), d);
  std::string_view text(buf, static_cast<size_t>(end - buf));
  if (ec != std::errc()) text = "nan";  // cannot happen: 64 bytes hold any shortest double
  if (std::isnan(d)) text = "nan";      // never "-nan": the sign of a NaN carries no meaning here
  out.append(text);
  if (text.find_first_of(".eEn") == std::string_view::npos) out.append(".0");  // "inf" has an 'n'
}

void append_string(std::string& out, std::string_view s) {
  out.push_back('"');
  for (char c : s) {
    switch (c) {
      case '"':
        out.append("\\\"");
        break;
      case '\\':
        out.append("\\\\");
        break;
      case '\n':
        out.append("\\n");
        break;
      case '\r':
        out.append("\\r");
        break;
      case '\t':
        out.append("\\t");
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          char hex[8];
          std::snprintf(hex, sizeof(hex), "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out.append(hex);
        } else {
          out.push_back(c);
        }
    }
  }
  out.push_back('"');
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r' || s.back() == '\n')) {
    s.remove_suffix(1);
  }
  return s;
}

// A number token: an int64 when it is all digits (with an optional '-'), else a double.
enum class NumberKind { kInt, kDouble, kBad, kIntOutOfRange };

NumberKind parse_number(std::string_view t, int64_t& i, double& d) {
  if (t.empty()) return NumberKind::kBad;
  const char* first = t.data();
  const char* last = t.data() + t.size();
  size_t digits_from = t.front() == '-' ? 1 : 0;
  bool all_digits = t.size() > digits_from;
  for (size_t k = digits_from; k < t.size(); ++k) all_digits = all_digits && t[k] >= '0' && t[k] <= '9';
  if (all_digits) {
    auto [p, ec] = std::from_chars(first, last, i);
    if (ec == std::errc::result_out_of_range) return NumberKind::kIntOutOfRange;
    return ec == std::errc() && p == last ? NumberKind::kInt : NumberKind::kBad;
  }
  auto [p, ec] = std::from_chars(first, last, d);
  if (ec != std::errc() || p != last) return NumberKind::kBad;
  return NumberKind::kDouble;
}

Status parse_string(std::string_view t, std::string& out) {
  // t starts with '"'.
  std::string s;
  size_t k = 1;
  for (; k < t.size(); ++k) {
    char c = t[k];
    if (c == '"') break;
    if (c != '\\') {
      s.push_back(c);
      continue;
    }
    if (++k == t.size()) break;
    switch (t[k]) {
      case '"':
        s.push_back('"');
        break;
      case '\\':
        s.push_back('\\');
        break;
      case 'n':
        s.push_back('\n');
        break;
      case 'r':
        s.push_back('\r');
        break;
      case 't':
        s.push_back('\t');
        break;
      case 'x': {
        unsigned byte = 0;
        auto [p, ec] = std::from_chars(t.data() + k + 1, t.data() + std::min(t.size(), k + 3), byte, 16);
        if (ec != std::errc() || p != t.data() + k + 3) {
          return Status::error("\\x needs two hex digits");
        }
        s.push_back(static_cast<char>(byte));
        k += 2;
        break;
      }
      default:
        return Status::error(std::string("unknown escape \\") + t[k]);
    }
  }
  if (k >= t.size()) {
    return Status::error("string has no closing quote");
  }
  if (k + 1 != t.size()) {
    return Status::error("text after the closing quote");
  }
  out = std::move(s);
  return Status();
}

}  // namespace

std::string format_value(const Value& v) {
  std::string out;
  switch (type_of(v)) {
    case ValueType::kInt64:
      out = std::to_string(std::get<int64_t>(v));
      break;
    case ValueType::kDouble:
      append_double(out, std::get<double>(v));
      break;
    case ValueType::kString:
      append_string(out, std::get<std::string>(v));
      break;
    case ValueType::kInt64Array: {
      out.push_back('[');
      const auto& a = std::get<std::vector<int64_t>>(v);
      for (size_t k = 0; k < a.size(); ++k) {
        if (k > 0) out.push_back(',');
        out.append(std::to_string(a[k]));
      }
      out.push_back(']');
      break;
    }
    case ValueType::kDoubleArray: {
      out.push_back('[');
      const auto& a = std::get<std::vector<double>>(v);
      for (size_t k = 0; k < a.size(); ++k) {
        if (k > 0) out.push_back(',');
        append_double(out, a[k]);
      }
      out.push_back(']');
      break;
    }
    case ValueType::kDeleted:
      out = "<deleted>";  // never parses: a tombstone is not a value anyone can set
      break;
  }
  return out;
}

std::string quote_text(std::string_view text) {
  std::string out;
  append_string(out, text.size() > kMaxQuotedBytes ? std::string(text.substr(0, kMaxQuotedBytes)) + "..."
                                                   : std::string(text));
  return out;
}

Status parse_value(std::string_view text, Value& out) {
  const std::string_view t = trim(text);
  const std::string where = "value " + quote_text(t) + ": ";

  if (t.empty()) return Status::error("value \"\": empty (want a number, \"string\" or [array])");
  if (t.front() == '"') {
    std::string s;
    Status st = parse_string(t, s);
    if (!st.ok()) return Status::error(where + st.message());
    out = std::move(s);
    return Status();
  }
  if (t.front() == '[') {
    if (t.back() != ']') return Status::error(where + "array has no closing ']'");
    std::string_view body = trim(t.substr(1, t.size() - 2));
    std::vector<int64_t> ints;
    std::vector<double> doubles;
    bool any_double = false;
    size_t index = 0;
    while (!body.empty()) {
      ++index;
      size_t comma = body.find(',');
      std::string_view element = trim(body.substr(0, comma));
      int64_t i = 0;
      double d = 0;
      switch (parse_number(element, i, d)) {
        case NumberKind::kInt:
          ints.push_back(i);
          doubles.push_back(static_cast<double>(i));
          break;
        case NumberKind::kDouble:
          any_double = true;
          doubles.push_back(d);
          break;
        case NumberKind::kIntOutOfRange:
          return Status::error(where + "element " + std::to_string(index) + " is out of range for int64");
        case NumberKind::kBad:
          return Status::error(where + "element " + std::to_string(index) + " is not a number");
      }
      if (comma == std::string_view::npos) break;
      body = trim(body.substr(comma + 1));
      if (body.empty()) return Status::error(where + "element " + std::to_string(index + 1) + " is missing");
    }
    if (any_double || index == 0) {
      out = std::move(doubles);
    } else {
      out = std::move(ints);
    }
    return Status();
  }
  int64_t i = 0;
  double d = 0;
  switch (parse_number(t, i, d)) {
    case NumberKind::kInt:
      out = i;
      return Status();
    case NumberKind::kDouble:
      out = d;
      return Status();
    case NumberKind::kIntOutOfRange:
      return Status::error(where + "out of range for int64 (write 1e19 for a double)");
    case NumberKind::kBad:
      break;
  }
  return Status::error(where + "not a number, \"string\" or [array]");
}

}  // namespace flotilla::kb
