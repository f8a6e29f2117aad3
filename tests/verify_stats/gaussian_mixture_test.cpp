// The Gaussian-mixture fit and the joint block of an importance-sampling proposal (--ce-mixture K), on
// synthetic problems with known answers (no processes).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/verify_stats/input_specs.h"
#include "verify/stats/cross_entropy.h"
#include "verify/stats/gaussian_mixture.h"
#include "verify/stats/importance_tally.h"
#include "verify/stats/proposal.h"
#include "verify/stats/special_functions.h"

namespace flotilla::verify {
namespace {

// Tests that two weighted, correlated clusters are recovered: weights, means and covariances within a few
// standard errors of the generating ones, whatever order the points come in.
TEST(GaussianMixture, RecoversTwoCorrelatedClusters) {
  const CounterRng rng(5);
  std::vector<std::vector<double>> points;
  std::vector<double> weights;
  for (uint64_t i = 0; i < 4000; ++i) {
    const double z1 = normal_quantile(rng.uniform01(i, 0)), z2 = normal_quantile(rng.uniform01(i, 1));
    const bool left = rng.uniform01(i, 2) < 0.3;
    const double sx = left ? 0.5 : 1.0;
    // x ~ N(+-3, sx^2), y = 0.8 x-offset + noise: correlation 0.8 within each cluster.
    points.push_back({(left ? -3.0 : 3.0) + sx * z1, sx * (0.8 * z1 + 0.6 * z2)});
    weights.push_back(1.0);
  }
  const GaussianMixture m = fit_gaussian_mixture(points, weights, 2, {1e-9, 1e-9}, 0.0);
  ASSERT_TRUE(gaussian_mixture_valid(m, 2));
  ASSERT_EQ(m.size(), 2u);
  const GaussianComponent& l = m[0].mean[0] < 0 ? m[0] : m[1];
  const GaussianComponent& r = m[0].mean[0] < 0 ? m[1] : m[0];
  EXPECT_NEAR(l.weight, 0.3, 0.03);
  EXPECT_NEAR(l.mean[0], -3.0, 0.05);
  EXPECT_NEAR(r.mean[0], 3.0, 0.05);
  EXPECT_NEAR(l.covariance[0], 0.25, 0.03);
  EXPECT_NEAR(l.covariance[1] / std::sqrt(l.covariance[0] * l.covariance[3]), 0.8, 0.03);
  EXPECT_NEAR(r.covariance[0], 1.0, 0.08);
  EXPECT_NEAR(r.covariance[1], 0.8, 0.08);
  EXPECT_EQ(l.covariance[1], l.covariance[2]);
  // The density integrates the weights: a point at a cluster's centre is dominated by it.
  EXPECT_GT(gaussian_mixture_log_pdf(m, {-3.0, 0.0}), gaussian_mixture_log_pdf(m, {0.0, 0.0}) + 5);
}

// Tests that weights act as point multiplicities: one cluster counted with weight 3 reads as 3 points each.
TEST(GaussianMixture, WeightsCountAsMultiplicities) {
  std::vector<std::vector<double>> points = {{-1}, {-1.2}, {-0.8}, {1}, {1.2}, {0.8}};
  const GaussianMixture heavy = fit_gaussian_mixture(points, {3, 3, 3, 1, 1, 1}, 2, {1e-6}, 0.0);
  ASSERT_EQ(heavy.size(), 2u);
  const double left = heavy[0].mean[0] < 0 ? heavy[0].weight : heavy[1].weight;
  EXPECT_NEAR(left, 0.75, 1e-6);
  EXPECT_TRUE(fit_gaussian_mixture({}, {}, 2, {}, 4.0).empty());
}

// The two-sided, coupled rare event of scenarios/rare/guard-offset-rare.conf in miniature: g ~ N(0, 0.28),
// y ~ N(0, 0.5), x ~ uniform(8, 20); failure iff |g - 3 y / x| > 1. Given x, g - 3 y / x is normal with
// variance 0.28^2 + (1.5 / x)^2, so p is one integral over x.
double two_sided_exact() {
  double p = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = 8 + 12 * (i + 0.5) / n;
    p += 2 * normal_upper_tail(1 / std::sqrt(0.28 * 0.28 + std::pow(1.5 / x, 2))) / n;
  }
  return p;
}

// Runs cross-entropy (1,000 samples per iteration) then 4,000 importance samples; returns the tally.
ImportanceTally two_sided_campaign(const std::vector<InputSpec>& specs, size_t mixture, int& iterations) {
  auto margin = [](const std::vector<InputValue>& v) {
    return std::fabs(v[0].number - 3 * v[1].number / v[2].number);
  };
  const CounterRng rng(21);
  Proposal p = nominal_proposal(specs);
  if (mixture > 0) p = with_joint_normals(specs, p);
  iterations = 0;
  for (bool reached = false; !reached && iterations < 12; ++iterations) {
    std::vector<CeScored> samples;
    for (uint64_t j = 0; j < 1000; ++j) {
      const WeightedDraw d = draw_from_proposal(specs, p, rng, (uint64_t{1} << 40) * (iterations + 1) + j);
      samples.push_back(CeScored{d.values, d.weight, std::min(1.0, margin(d.values))});
    }
    const CeStep step = cross_entropy_step(specs, p, samples, 0.1, 1.0, 0.7, std::max<size_t>(1, mixture));
    reached = step.reached;
    p = step.next;
  }
  ImportanceTally is;
  for (uint64_t t = 0; t < 4000; ++t) {
    const WeightedDraw d = draw_from_proposal(specs, p, rng, t);
    EXPECT_NEAR(d.weight, likelihood_ratio(specs, p, d.values), 1e-9 * d.weight);
    is.add(d.weight, margin(d.values) > 1);
  }
  return is;
}

// Tests that a two-component joint block finds both sides of the coupled region and estimates p within
// three standard errors, with a per-sample relative variance at least 4 x below that of one independent
// normal per input (here 2.8 against 21.9; crude Monte Carlo's is (1 - p) / p = 917).
TEST(ImportanceSampling, JointMixtureFollowsATwoSidedCoupledFailureRegion) {
  const auto specs = specs_of({{"g", "normal(0, 0.28)"}, {"y", "normal(0, 0.5)"}, {"x", "uniform(8, 20)"}});
  const double exact = two_sided_exact();
  int it_joint = 0, it_independent = 0;
  const ImportanceTally joint = two_sided_campaign(specs, 2, it_joint);
  const ImportanceTally independent = two_sided_campaign(specs, 0, it_independent);
  auto relvar = [](const ImportanceTally& t) {
    return std::pow(t.standard_error() / t.estimate(), 2) * static_cast<double>(t.trials);
  };
  std::printf("exact=%.5g joint: est=%.5g relvar=%.1f iterations=%d; independent: est=%.5g relvar=%.1f\n",
              exact, joint.estimate(), relvar(joint), it_joint, independent.estimate(), relvar(independent));
  EXPECT_NEAR(joint.estimate(), exact, 3 * joint.standard_error());
  EXPECT_NEAR(independent.estimate(), exact, 3 * independent.standard_error());
  EXPECT_LT(relvar(joint) * 4, relvar(independent));
  EXPECT_LT(relvar(joint), 6.0);
}

// Tests the joint block's text: it round-trips exactly, replaces its inputs' own lines, and bad lines are
// named.
TEST(Proposal, JointBlockTextRoundTripsAndErrorsNameTheKey) {
  const auto specs = specs_of({{"g", "normal(0, 0.28)"}, {"x", "uniform(8, 20)"}, {"y", "normal(1, 0.5)"}});
  Proposal p = with_joint_normals(specs, nominal_proposal(specs));
  ASSERT_EQ(p.joint.inputs, (std::vector<size_t>{0, 2}));
  p.joint.mixture = {GaussianComponent{0.25, {1.0, 0.5}, {0.04, 0.01, 0.01, 0.3}},
                     GaussianComponent{0.75, {-1.0, 1.5}, {0.05, -0.02, -0.02, 0.2}}};
  const std::string text = format_proposal(specs, p);
  EXPECT_NE(text.find("joint.inputs = g, y\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("input.g"), std::string::npos) << text;
  auto back = parse_proposal(specs, text, "p.txt");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(format_proposal(specs, back.value()), text);

  auto error_of = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    auto r = parse_proposal(specs, t, "p.txt");
    return r.ok() ? std::string("(accepted)") : r.error();
  };
  EXPECT_NE(error_of("g, y", "g, x").find("x is not a normal input"), std::string::npos);
  EXPECT_NE(error_of("g, y", "y, g").find("in the scenario's order"), std::string::npos);
  EXPECT_NE(error_of("joint.2.weight = 0.75", "joint.3.weight = 0.75").find("joint.2: needs .weight"),
            std::string::npos);
  EXPECT_NE(error_of("joint.1.mean = 1, 0.5", "joint.1.mean = 1").find("1 numbers for 2 inputs"),
            std::string::npos);
  EXPECT_NE(error_of("joint.1.weight = 0.25", "joint.1.weight = 0.5").find("together 1"), std::string::npos);
  EXPECT_NE(error_of("0.040000000000000001, 0.01", "0.040000000000000001, 0.9").find("positive definite"),
            std::string::npos);
  EXPECT_NE(error_of("joint.1.weight", "joint.1.wait").find("joint.K.weight|mean|covariance"),
            std::string::npos);
  const std::string both = error_of("joint.inputs", "input.g = normal(0, 1)\njoint.inputs");
  EXPECT_NE(both.find("input.g: also in joint.inputs"), std::string::npos) << both;
}

// Tests that a joint block's weights are its likelihood ratios and average 1 (E_g[f/g] = 1).
TEST(Proposal, JointBlockWeightsHaveMeanOne) {
  const auto specs = specs_of({{"g", "normal(0, 0.28)"}, {"x", "uniform(8, 20)"}, {"y", "normal(1, 0.5)"}});
  Proposal p = with_joint_normals(specs, nominal_proposal(specs));
  p.marginals[1].alpha = 3;
  p.joint.mixture = {GaussianComponent{0.4, {0.8, 0.0}, {0.05, 0.03, 0.03, 0.4}},
                     GaussianComponent{0.6, {-0.8, 2.0}, {0.05, -0.03, -0.03, 0.4}}};
  const CounterRng rng(9);
  ImportanceTally all;
  for (uint64_t t = 0; t < 40000; ++t) {
    const WeightedDraw d = draw_from_proposal(specs, p, rng, t);
    EXPECT_NEAR(d.weight, likelihood_ratio(specs, p, d.values), 1e-12 * d.weight);
    EXPECT_LE(d.weight, 1 / (p.lambda * p.lambda) * (1 + 1e-12));  // the block's mixture, x's mixture
    all.add(d.weight, true);
  }
  EXPECT_NEAR(all.estimate(), 1.0, 4 * all.standard_error());
}

}  // namespace
}  // namespace flotilla::verify
