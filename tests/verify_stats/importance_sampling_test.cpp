// The proposal, the cross-entropy iteration and the importance-sampling tally on synthetic problems whose
// failure probability is known exactly (no processes): a small version of the validation docs/VERIFY.md
// reports for real SIL campaigns.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/verify_stats/input_specs.h"
#include "verify/stats/cross_entropy.h"
#include "verify/stats/importance_tally.h"
#include "verify/stats/proposal.h"
#include "verify/stats/special_functions.h"

namespace flotilla::verify {
namespace {

// x, y uniform, n normal, c a choice: the four families.
std::vector<InputSpec> four_inputs() {
  return specs_of(
      {{"x", "uniform(0, 10)"}, {"n", "normal(0, 1)"}, {"k", "int(1, 4)"}, {"c", "choice(a, b, c)"}});
}

// Tests that the nominal proposal with lambda 1 draws exactly what draw_input() draws, with weight 1.
TEST(Proposal, NominalWithLambdaOneIsTheScenariosOwnDraw) {
  const auto specs = four_inputs();
  const Proposal p = nominal_proposal(specs, 1.0);
  const CounterRng rng(7);
  for (uint64_t t = 0; t < 50; ++t) {
    const WeightedDraw d = draw_from_proposal(specs, p, rng, t);
    EXPECT_EQ(d.weight, 1.0);
    for (size_t i = 0; i < specs.size(); ++i)
      EXPECT_EQ(d.values[i].text(), draw_input(specs[i], rng, t, static_cast<uint32_t>(i)).text());
  }
}

// A tilted proposal for four_inputs().
Proposal tilted(const std::vector<InputSpec>& specs) {
  Proposal p = nominal_proposal(specs, 0.1);
  p.marginals[0].alpha = 5;
  p.marginals[0].beta = 1.2;
  p.marginals[1].mean = 2;
  p.marginals[1].sd = 0.5;
  p.marginals[2].probabilities = {0.1, 0.1, 0.1, 0.7};
  p.marginals[3].probabilities = {0.05, 0.05, 0.9};
  return p;
}

// Tests that each draw's weight is the likelihood ratio of its values, never above lambda^-inputs, and
// that the weights average 1 (E_g[f/g] = 1) within four standard errors over 20,000 draws.
TEST(Proposal, WeightsAreLikelihoodRatiosWithMeanOne) {
  const auto specs = four_inputs();
  const Proposal p = tilted(specs);
  const CounterRng rng(3);
  ImportanceTally all;
  for (uint64_t t = 0; t < 20000; ++t) {
    const WeightedDraw d = draw_from_proposal(specs, p, rng, t);
    EXPECT_NEAR(d.weight, likelihood_ratio(specs, p, d.values), 1e-12 * d.weight);
    EXPECT_LE(d.weight, std::pow(1 / p.lambda, 4) * (1 + 1e-12));
    all.add(d.weight, true);  // every trial "fails": the estimate is the mean weight
  }
  EXPECT_NEAR(all.estimate(), 1.0, 4 * all.standard_error());
}

// Tests that the text form round-trips exactly and that errors name the line and the input.
TEST(Proposal, TextRoundTripsAndErrorsNameTheLine) {
  const auto specs = four_inputs();
  const Proposal p = tilted(specs);
  const std::string text = format_proposal(specs, p);
  auto back = parse_proposal(specs, text, "proposal.txt");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(format_proposal(specs, back.value()), text);
  auto bad = parse_proposal(specs, "lambda = 0.1\ninput.x = normal(1, 2)\n", "p.txt");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("p.txt:2: input.x: a beta(...)"), std::string::npos) << bad.error();
  auto missing = parse_proposal(specs, "lambda = 0.1\ninput.x = beta(1, 1)\n", "p.txt");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("input.n missing"), std::string::npos) << missing.error();
}

// Tests the whole method on a rare event of known probability: failure iff x > 9.95 (of uniform(0, 10))
// and n > 1.5 (of normal(0, 1)) and k = 4 (of int(1, 4)): p = 0.005 * (1 - Phi(1.5)) * 0.25 = 8.35e-5.
// Cross-entropy iterations of 1,000 samples find the region; then 4,000 importance samples estimate p
// within three standard errors at under 20 % relative error, where crude Monte Carlo would need about
// 2.3 million samples for that precision.
TEST(ImportanceSampling, CrossEntropyThenImportanceSamplingFindsAKnownRareProbability) {
  const auto specs = specs_of({{"x", "uniform(0, 10)"}, {"n", "normal(0, 1)"}, {"k", "int(1, 4)"}});
  const double exact = 0.005 * normal_upper_tail(1.5) * 0.25;
  // A danger score that reaches 1 exactly on failure: the least of the three conditions' progress.
  auto score = [](const std::vector<InputValue>& v) {
    return std::min({v[0].number / 9.95, v[1].number / 1.5, v[2].number == 4 ? 1.0 : 0.9});
  };
  auto failed = [](const std::vector<InputValue>& v) {
    return v[0].number > 9.95 && v[1].number > 1.5 && v[2].number == 4;
  };
  const CounterRng rng(11);
  Proposal p = nominal_proposal(specs);
  int iterations = 0;
  for (bool reached = false; !reached && iterations < 12; ++iterations) {
    std::vector<CeScored> samples;
    for (uint64_t j = 0; j < 1000; ++j) {
      const WeightedDraw d = draw_from_proposal(specs, p, rng, (uint64_t{1} << 40) * (iterations + 1) + j);
      samples.push_back(CeScored{d.values, d.weight, score(d.values)});
    }
    const CeStep step = cross_entropy_step(specs, p, samples, 0.1, 1.0);
    reached = step.reached;
    p = step.next;
  }
  EXPECT_LT(iterations, 12) << "cross-entropy did not reach the failure level";
  ImportanceTally is;
  for (uint64_t t = 0; t < 4000; ++t) {
    const WeightedDraw d = draw_from_proposal(specs, p, rng, t);
    is.add(d.weight, failed(d.values));
  }
  std::printf("is: iterations=%d failures=%llu estimate=%.4g exact=%.4g rel_error=%.3f fess=%.1f ess=%.1f\n",
              iterations, (unsigned long long)is.failures, is.estimate(), exact, is.relative_error(0.95),
              is.failure_effective_sample_size(), is.effective_sample_size());
  EXPECT_GT(is.failures, 100u);
  EXPECT_NEAR(is.estimate(), exact, 3 * is.standard_error()) << "estimate " << is.estimate();
  EXPECT_LT(is.relative_error(0.95), 0.2);
  EXPECT_GT(is.failure_effective_sample_size(), 30.0);
  const double crude_n = std::pow(1.96 / is.relative_error(0.95), 2) * (1 - exact) / exact;
  EXPECT_GT(crude_n, 100 * 4000.0 + 1000.0 * iterations);
}

// Tests the tally's figures on a hand-computed example.
TEST(ImportanceTally, FiguresOfASmallSample) {
  ImportanceTally t;
  t.add(0.5, true);
  t.add(2.0, false);
  t.add(1.5, true);
  t.add(1.0, false);
  EXPECT_DOUBLE_EQ(t.estimate(), 0.5);  // (0.5 + 1.5) / 4
  // w 1{fail} = 0.5, 0, 1.5, 0: mean 0.5, sample variance (0 + 0.25 + 1 + 0.25) / 3 = 0.5.
  EXPECT_DOUBLE_EQ(t.standard_error(), std::sqrt(0.5 / 4));
  EXPECT_DOUBLE_EQ(t.effective_sample_size(), 25.0 / 7.5);
  EXPECT_DOUBLE_EQ(t.failure_effective_sample_size(), 4.0 / 2.5);
  const ProportionInterval ci = t.interval(0.95);
  EXPECT_NEAR(ci.lower, std::max(0.0, 0.5 - 1.959963984540054 * std::sqrt(0.125)), 1e-12);
}

}  // namespace
}  // namespace flotilla::verify
