#include "verify/stats/input_spec.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>

namespace flotilla::verify {
namespace {

/// Removes every whitespace character: the grammar has no token that contains spaces (labels are trimmed).
std::string strip_spaces(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c != ' ' && c != '\t' && c != '\n' && c != '\r') out.push_back(c);
  }
  return out;
}

/// Splits "a,b,c" on commas, keeping empty fields (so "a,,b" reports the empty label).
std::vector<std::string> split_commas(std::string_view text) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    fields.emplace_back(
        text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

/// Parses the whole of `text` as a finite double.
bool parse_number(const std::string& text, double* value) {
  if (text.empty()) return false;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (*first == '+') ++first;
  const auto [end, error] = std::from_chars(first, last, *value);
  return error == std::errc() && end == last && std::isfinite(*value);
}

std::string format_number(double value) {
  if (std::floor(value) == value && std::fabs(value) < 1e15) {
    return std::to_string(static_cast<long long>(value));
  }
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

}  // namespace

std::string InputValue::text() const {
  return categorical ? label : format_number(number);
}

Outcome<InputSpec> parse_input_spec(std::string_view name, std::string_view text) {
  const std::string where = "input." + std::string(name) + ": ";
  const auto fail = [&](const std::string& reason) { return Outcome<InputSpec>::failure(where + reason); };
  if (name.empty()) return Outcome<InputSpec>::failure("input: empty name");
  const std::string compact = strip_spaces(text);
  const std::size_t open = compact.find('(');
  if (open == std::string::npos || compact.empty() || compact.back() != ')') {
    return fail("'" + std::string(text) +
                "' is not of the form uniform(a,b) | normal(mu,sigma) | int(a,b) | choice(v1,v2,...)");
  }
  const std::string family = compact.substr(0, open);
  const std::string body = compact.substr(open + 1, compact.size() - open - 2);
  if (body.find_first_of("()") != std::string::npos)
    return fail("unexpected parenthesis in '" + std::string(text) + "'");
  InputSpec spec;
  spec.name = std::string(name);
  std::vector<std::string> fields = split_commas(body);

  if (family == "choice") {
    spec.kind = InputKind::kChoice;
    std::set<std::string> seen;
    // Labels keep their inner spaces: re-split the original body rather than the compacted one.
    const std::size_t raw_open = text.find('(');
    const std::size_t raw_close = text.rfind(')');
    std::vector<std::string> labels = split_commas(text.substr(raw_open + 1, raw_close - raw_open - 1));
    for (auto& label : labels) {
      const auto first = label.find_first_not_of(" \t\r\n");
      const auto last = label.find_last_not_of(" \t\r\n");
      label = first == std::string::npos ? std::string() : label.substr(first, last - first + 1);
      if (label.empty()) return fail("choice(...) has an empty value");
      if (!seen.insert(label).second) return fail("choice(...) lists '" + label + "' twice");
    }
    spec.choices = std::move(labels);
    return Outcome<InputSpec>::success(std::move(spec));
  }

  if (family != "uniform" && family != "normal" && family != "int") {
    return fail("unknown distribution '" + family + "', expected uniform, normal, int or choice");
  }
  const std::string signature = family == "normal" ? "normal(mu,sigma)" : family + "(a,b)";
  if (fields.size() != 2) {
    return fail(signature + " needs 2 numbers, got " + std::to_string(fields.size()) + " fields");
  }
  if (!parse_number(fields[0], &spec.a))
    return fail(signature + ": '" + fields[0] + "' is not a finite number");
  if (!parse_number(fields[1], &spec.b))
    return fail(signature + ": '" + fields[1] + "' is not a finite number");
  const std::string got = ", got " + std::string(family == "normal" ? "mu=" : "a=") + format_number(spec.a) +
                          (family == "normal" ? " sigma=" : " b=") + format_number(spec.b);
  if (family == "uniform") {
    spec.kind = InputKind::kUniform;
    if (!(spec.a < spec.b)) return fail("uniform(a,b) needs a < b" + got);
    // a + (b - a) * u: with b - a beyond the largest double every draw would be infinite.
    if (!std::isfinite(spec.b - spec.a)) return fail("uniform(a,b) needs a finite b - a" + got);
  } else if (family == "normal") {
    spec.kind = InputKind::kNormal;
    if (!(spec.b > 0.0)) return fail("normal(mu,sigma) needs sigma > 0" + got);
    // A draw is mu + sigma * z with |z| < 10 (Box-Muller from 64-bit uniforms): keep every draw finite.
    if (!std::isfinite(std::fabs(spec.a) + 10.0 * spec.b))
      return fail("normal(mu,sigma) needs |mu| + 10 sigma to be a finite number" + got);
  } else {
    spec.kind = InputKind::kInt;
    constexpr double kLimit = 9.0e15;  // integers stay exact in a double below 2^53
    if (std::floor(spec.a) != spec.a || std::floor(spec.b) != spec.b)
      return fail("int(a,b) needs integers" + got);
    if (std::fabs(spec.a) > kLimit || std::fabs(spec.b) > kLimit)
      return fail("int(a,b) needs |a|, |b| <= 9e15" + got);
    if (!(spec.a <= spec.b)) return fail("int(a,b) needs a <= b" + got);
  }
  return Outcome<InputSpec>::success(std::move(spec));
}

InputValue draw_input(const InputSpec& spec, const CounterRng& rng, std::uint64_t trial,
                      std::uint32_t input_index) {
  InputValue value;
  switch (spec.kind) {
    case InputKind::kUniform:
      value.number = spec.a + (spec.b - spec.a) * rng.uniform01(trial, input_index);
      break;
    case InputKind::kNormal:
      value.number = rng.normal(trial, input_index, spec.a, spec.b);
      break;
    case InputKind::kInt:
      value.number = static_cast<double>(rng.uniform_int(
          trial, input_index, static_cast<std::int64_t>(spec.a), static_cast<std::int64_t>(spec.b)));
      break;
    case InputKind::kChoice: {
      value.categorical = true;
      const auto last = static_cast<std::int64_t>(spec.choices.size()) - 1;
      value.label =
          spec.choices.empty()
              ? std::string()
              : spec.choices[static_cast<std::size_t>(rng.uniform_int(trial, input_index, 0, last))];
      break;
    }
  }
  return value;
}

}  // namespace flotilla::verify
