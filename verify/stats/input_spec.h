#pragma once
// Scenario input distributions: `uniform(a,b) | normal(mu,sigma) | int(a,b) | choice(v1,v2,...)`, parsed from
// text and drawn per trial from a CounterRng.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "verify/stats/counter_rng.h"
#include "verify/stats/outcome.h"

namespace flotilla::verify {

/// The family of an input distribution.
enum class InputKind {
  kUniform,  ///< continuous uniform on the open interval (a, b), numeric
  kNormal,   ///< normal with mean a and standard deviation b, numeric
  kInt,      ///< integer uniform on [a, b] inclusive, numeric
  kChoice,   ///< one of a list of labels with equal probability, categorical
};

/// One parsed input: its name, family and parameters.
struct InputSpec {
  std::string name;  ///< input name, e.g. "speed" (used in messages and design columns)
  InputKind kind = InputKind::kUniform;
  double a = 0.0;                    ///< uniform/int: lower bound; normal: mean
  double b = 0.0;                    ///< uniform/int: upper bound; normal: standard deviation
  std::vector<std::string> choices;  ///< kChoice only: the labels, in the order written

  /// True for kChoice (enters a regression as 0/1 indicators), false for the numeric families.
  bool is_categorical() const { return kind == InputKind::kChoice; }
};

/// One drawn value: a number for numeric inputs, a label for categorical ones.
struct InputValue {
  bool categorical = false;  ///< true when `label` holds the value
  double number = 0.0;       ///< the value of a numeric input
  std::string label;         ///< the value of a categorical input

  /// The value as text: the label, or the number with up to 17 significant digits (integers without ".0").
  std::string text() const;
};

/// Parses `text` (whitespace anywhere between tokens is ignored) for the input called `name`.
/// Rules: uniform(a,b) needs finite a < b with a finite b - a; normal(mu,sigma) needs finite mu and sigma > 0
/// with |mu| + 10 sigma finite (so every draw is finite); int(a,b) needs
/// integer a <= b; choice(...) needs at least one non-empty, distinct label (labels may not contain ',' or
/// ')'). Fails with a message like "input.speed: uniform(a,b) needs a < b, got a=3 b=1".
Outcome<InputSpec> parse_input_spec(std::string_view name, std::string_view text);

/// Draws the value of `spec` for one trial. `input_index` is the input's position in the scenario (it is the
/// draw index of the CounterRng), so each input of each trial has its own independent stream.
InputValue draw_input(const InputSpec& spec, const CounterRng& rng, std::uint64_t trial,
                      std::uint32_t input_index);

}  // namespace flotilla::verify
