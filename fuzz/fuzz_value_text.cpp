// Feeds arbitrary text to the value grammar of the shell's `set KEY VALUE` (kb::parse_value: int64, double,
// "string", [int64,...], [double,...]).
// Invariants: a parsed value formats to one line that parses back to the same value (same type, same
// elements, NaN for NaN; an empty int64[] comes back as an empty double[], as documented); a failure leaves
// the output untouched and names the problem.
#include <cmath>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "fuzz/fuzz_input.h"
#include "kb/value_text.h"

namespace {

using namespace flotilla::kb;

bool same_double(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;  // -0.0 and 0.0 are the same value
}

bool same_value(const Value& a, const Value& b) {
  if (const auto* x = std::get_if<std::vector<int64_t>>(&a); x != nullptr && x->empty()) {
    const auto* y = std::get_if<std::vector<double>>(&b);
    return y != nullptr && y->empty();
  }
  if (a.index() != b.index()) return false;
  if (const auto* x = std::get_if<double>(&a)) return same_double(*x, std::get<double>(b));
  if (const auto* x = std::get_if<std::vector<double>>(&a)) {
    const auto& y = std::get<std::vector<double>>(b);
    if (x->size() != y.size()) return false;
    for (size_t i = 0; i < x->size(); ++i) {
      if (!same_double((*x)[i], y[i])) return false;
    }
    return true;
  }
  return a == b;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Value v = std::string("untouched");
  const flotilla::Status s = parse_value(text, v);
  if (!s.ok()) {
    FLOTILLA_FUZZ_CHECK(!s.message().empty());
    FLOTILLA_FUZZ_CHECK(std::get<std::string>(v) == "untouched");
    return 0;
  }
  const std::string formatted = format_value(v);
  FLOTILLA_FUZZ_CHECK(formatted.find('\n') == std::string::npos);
  Value again;
  FLOTILLA_FUZZ_CHECK(parse_value(formatted, again).ok());
  FLOTILLA_FUZZ_CHECK(same_value(v, again));
  return 0;
}
