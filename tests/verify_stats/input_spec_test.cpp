#include "verify/stats/input_spec.h"

#include <cmath>
#include <set>
#include <string>

#include <gtest/gtest.h>

namespace flotilla::verify {
namespace {

// Tests that each family parses, with whitespace anywhere between tokens.
TEST(InputSpec, ParsesEveryFamilyWithWhitespace) {
  const auto u = parse_input_spec("speed", "  uniform ( 0.5 , 2 ) ");
  ASSERT_TRUE(u.ok()) << u.error();
  EXPECT_EQ(u.value().kind, InputKind::kUniform);
  EXPECT_EQ(u.value().a, 0.5);
  EXPECT_EQ(u.value().b, 2.0);
  const auto n = parse_input_spec("wind", "normal(-1e-1,\t3)");
  ASSERT_TRUE(n.ok()) << n.error();
  EXPECT_EQ(n.value().kind, InputKind::kNormal);
  EXPECT_EQ(n.value().a, -0.1);
  const auto i = parse_input_spec("count", "int(1, 4)");
  ASSERT_TRUE(i.ok()) << i.error();
  EXPECT_EQ(i.value().kind, InputKind::kInt);
  const auto c = parse_input_spec("shape", "choice( line , arc,onion ring )");
  ASSERT_TRUE(c.ok()) << c.error();
  EXPECT_TRUE(c.value().is_categorical());
  EXPECT_EQ(c.value().choices, (std::vector<std::string>{"line", "arc", "onion ring"}));
}

// Tests that a reversed uniform names the input and the rule broken.
TEST(InputSpec, RejectsReversedUniform) {
  EXPECT_EQ(parse_input_spec("speed", "uniform(3,1)").error(),
            "input.speed: uniform(a,b) needs a < b, got a=3 b=1");
}

// Tests that a non-positive sigma is rejected.
TEST(InputSpec, RejectsNonPositiveSigma) {
  EXPECT_EQ(parse_input_spec("wind", "normal(0,0)").error(),
            "input.wind: normal(mu,sigma) needs sigma > 0, got mu=0 sigma=0");
}

// Tests that a spec whose draws could overflow to infinity is refused (fuzz_scenario's draw invariant:
// uniform(-1e308,1e308) drew inf, as b - a overflows), while wide but finite ones still draw finite values.
TEST(InputSpec, RejectsSpecsWhoseDrawsOverflow) {
  const auto wide = parse_input_spec("x", "uniform(-1e308,1e308)");
  ASSERT_FALSE(wide.ok());
  EXPECT_NE(wide.error().find("uniform(a,b) needs a finite b - a"), std::string::npos) << wide.error();
  const auto spread = parse_input_spec("y", "normal(1e308,1e307)");
  ASSERT_FALSE(spread.ok());
  EXPECT_NE(spread.error().find("normal(mu,sigma) needs |mu| + 10 sigma"), std::string::npos)
      << spread.error();
  const CounterRng rng(1);
  for (const char* text : {"uniform(-8e307,8e307)", "normal(0,1e306)"}) {
    const auto ok = parse_input_spec("z", text);
    ASSERT_TRUE(ok.ok()) << text << ": " << ok.error();
    for (uint64_t trial = 0; trial < 64; ++trial) {
      EXPECT_TRUE(std::isfinite(draw_input(ok.value(), rng, trial, 0).number)) << text;
    }
  }
}

// Tests that int bounds must be integers in order.
TEST(InputSpec, RejectsBadIntBounds) {
  EXPECT_EQ(parse_input_spec("n", "int(1.5,3)").error(), "input.n: int(a,b) needs integers, got a=1.5 b=3");
  EXPECT_EQ(parse_input_spec("n", "int(4,3)").error(), "input.n: int(a,b) needs a <= b, got a=4 b=3");
}

// Tests that malformed text, unknown families, wrong arity and bad numbers are reported.
TEST(InputSpec, RejectsMalformedText) {
  EXPECT_NE(parse_input_spec("x", "uniform 0 1").error().find("input.x: 'uniform 0 1' is not of the form"),
            std::string::npos);
  EXPECT_EQ(parse_input_spec("x", "gamma(1,2)").error(),
            "input.x: unknown distribution 'gamma', expected uniform, normal, int or choice");
  EXPECT_EQ(parse_input_spec("x", "uniform(1)").error(),
            "input.x: uniform(a,b) needs 2 numbers, got 1 fields");
  EXPECT_EQ(parse_input_spec("x", "uniform(a,1)").error(),
            "input.x: uniform(a,b): 'a' is not a finite number");
  EXPECT_EQ(parse_input_spec("x", "uniform(0,inf)").error(),
            "input.x: uniform(a,b): 'inf' is not a finite number");
}

// Tests that choice lists reject empty and duplicate values.
TEST(InputSpec, RejectsBadChoices) {
  EXPECT_EQ(parse_input_spec("s", "choice(a,,b)").error(), "input.s: choice(...) has an empty value");
  EXPECT_EQ(parse_input_spec("s", "choice(a, b, a)").error(), "input.s: choice(...) lists 'a' twice");
}

// Tests that draws are reproducible per (seed, trial, input index) and respect the bounds.
TEST(InputSpec, DrawsAreReproducibleAndInBounds) {
  const auto spec = parse_input_spec("speed", "uniform(2,3)").value();
  const CounterRng rng(99);
  for (std::uint64_t trial = 0; trial < 1000; ++trial) {
    const auto v = draw_input(spec, rng, trial, 4);
    ASSERT_FALSE(v.categorical);
    ASSERT_GT(v.number, 2.0);
    ASSERT_LT(v.number, 3.0);
    EXPECT_EQ(draw_input(spec, CounterRng(99), trial, 4).number, v.number);
  }
  EXPECT_NE(draw_input(spec, rng, 0, 4).number, draw_input(spec, rng, 0, 5).number);
}

// Tests that int and choice draws produce every allowed value and nothing else.
TEST(InputSpec, DiscreteDrawsCoverAllValues) {
  const CounterRng rng(1);
  const auto ints = parse_input_spec("n", "int(1,3)").value();
  const auto shapes = parse_input_spec("shape", "choice(line,arc,onion)").value();
  std::set<std::string> int_texts;
  std::set<std::string> labels;
  for (std::uint64_t trial = 0; trial < 300; ++trial) {
    int_texts.insert(draw_input(ints, rng, trial, 0).text());
    const auto v = draw_input(shapes, rng, trial, 1);
    EXPECT_TRUE(v.categorical);
    labels.insert(v.label);
  }
  EXPECT_EQ(int_texts, (std::set<std::string>{"1", "2", "3"}));
  EXPECT_EQ(labels, (std::set<std::string>{"arc", "line", "onion"}));
}

}  // namespace
}  // namespace flotilla::verify
