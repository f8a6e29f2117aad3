// Input specs for the importance-sampling tests, parsed from (name, text) pairs.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "verify/stats/input_spec.h"

namespace flotilla::verify {

/// The specs of `inputs`, in order; a spec that does not parse fails the calling test.
inline std::vector<InputSpec> specs_of(const std::vector<std::pair<std::string, std::string>>& inputs) {
  std::vector<InputSpec> specs;
  for (const auto& [name, text] : inputs) {
    auto s = parse_input_spec(name, text);
    EXPECT_TRUE(s.ok()) << s.error();
    specs.push_back(s.value());
  }
  return specs;
}

}  // namespace flotilla::verify
