#include "verify/stats/special_functions.h"

#include <cmath>

#include <gtest/gtest.h>

namespace flotilla::verify {
namespace {

// Reference values from SciPy 1.10.1 (Debian python3-scipy), produced with
//   /usr/bin/python3 -c "from scipy.special import betainc; print(repr(betainc(a, b, x)))"
struct BetaCase {
  double a, b, x, expected;
};
constexpr BetaCase kBetaCases[] = {
    {0.5, 0.5, 0.3, 0.3690101195655454},       {2.0, 3.0, 0.4, 0.5247999999999999},
    {10.0, 20.0, 0.35, 0.592386663663905},     {1e-3, 5.0, 0.2, 0.9997834456464285},
    {100.0, 200.0, 0.33, 0.45661816333401317}, {3.0, 1000.0, 0.001, 0.08057759036020175},
    {5.0, 1.0, 0.999, 0.995009990004999},
};

// Tests that the regularized incomplete beta function matches SciPy's betainc to 1e-12 relative.
TEST(RegularizedIncompleteBeta, MatchesScipy) {
  for (const auto& c : kBetaCases) {
    EXPECT_NEAR(regularized_incomplete_beta(c.a, c.b, c.x), c.expected, 1e-12 * c.expected)
        << "a=" << c.a << " b=" << c.b << " x=" << c.x;
  }
}

// Tests that I_x(a, b) is exactly 0 at x = 0 and 1 at x = 1.
TEST(RegularizedIncompleteBeta, EndpointsAreExact) {
  EXPECT_EQ(regularized_incomplete_beta(2.5, 3.5, 0.0), 0.0);
  EXPECT_EQ(regularized_incomplete_beta(2.5, 3.5, 1.0), 1.0);
}

// Tests that out-of-domain arguments give NaN rather than a number.
TEST(RegularizedIncompleteBeta, OutOfDomainIsNaN) {
  EXPECT_TRUE(std::isnan(regularized_incomplete_beta(0.0, 1.0, 0.5)));
  EXPECT_TRUE(std::isnan(regularized_incomplete_beta(1.0, -1.0, 0.5)));
  EXPECT_TRUE(std::isnan(regularized_incomplete_beta(1.0, 1.0, 1.5)));
}

// Tests that the inverse matches SciPy's betaincinv(3, 8, 0.025) = 0.06673951117773447, and reaches a
// quantile far below 1e-100: betaincinv(0.001, 5, 0.6) = 1.765140078134744e-223.
TEST(InverseRegularizedIncompleteBeta, MatchesScipy) {
  EXPECT_NEAR(inverse_regularized_incomplete_beta(3.0, 8.0, 0.025), 0.06673951117773447, 1e-12);
  EXPECT_NEAR(inverse_regularized_incomplete_beta(0.001, 5.0, 0.6) / 1.765140078134744e-223, 1.0, 1e-9);
}

// Tests that the inverse round-trips through the forward function, including deep tails (skipping quantiles
// that lie below the smallest normal double or closer to 1 than one ulp, which no double can represent).
TEST(InverseRegularizedIncompleteBeta, RoundTripsIncludingTails) {
  for (const auto& c : kBetaCases) {
    for (double p : {1e-12, 0.025, 0.5, 0.975, 1.0 - 1e-9}) {
      if (regularized_incomplete_beta(c.a, c.b, 1e-300) > p) continue;
      if (regularized_incomplete_beta(c.a, c.b, 1.0 - 0x1.0p-52) < p) continue;
      const double x = inverse_regularized_incomplete_beta(c.a, c.b, p);
      EXPECT_NEAR(regularized_incomplete_beta(c.a, c.b, x), p, 1e-9 * std::min(p, 1.0 - p) + 1e-14)
          << "a=" << c.a << " b=" << c.b << " p=" << p;
    }
  }
}

// Tests that the normal quantile matches SciPy's norm.ppf(0.975) = 1.959963984540054 and is antisymmetric.
TEST(NormalQuantile, MatchesScipyAndIsSymmetric) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(normal_quantile(0.025), -1.959963984540054, 1e-14);
  EXPECT_EQ(normal_quantile(0.5), 0.0);
}

// Tests that the normal quantile inverts the CDF deep in the lower tail.
TEST(NormalQuantile, InvertsCdfInTail) {
  for (double p : {1e-300, 1e-20, 1e-8, 0.01, 0.3}) {
    EXPECT_NEAR(normal_cdf(normal_quantile(p)) / p, 1.0, 1e-12) << "p=" << p;
  }
}

}  // namespace
}  // namespace flotilla::verify

namespace flotilla::verify {
namespace {

// Reference values from SciPy 1.10.1: scipy.special.gammaincc(a, x) and scipy.stats.chi2.sf(x, k).
TEST(RegularizedUpperGamma, MatchesScipy) {
  const double cases[][3] = {{0.5, 0.1, 0.6547208460185768}, {1, 3.0, 0.04978706836786395},
                             {2.5, 2.0, 0.5494159513527802}, {10, 25.0, 0.0002214766382487835},
                             {50, 40.0, 0.9296649333406051}, {3, 0.01, 0.9999998345783472}};
  for (const auto& c : cases) EXPECT_NEAR(regularized_upper_gamma(c[0], c[1]) / c[2], 1.0, 1e-12) << c[0];
  const double chi[][3] = {{3.84, 1, 0.05004352124870519},
                           {20.0, 5, 0.0012497305630313773},
                           {100.0, 30, 1.8568023365102314e-09},
                           {0.5, 2, 0.7788007830714049}};
  for (const auto& c : chi) EXPECT_NEAR(chi_square_upper_tail(c[0], c[1]) / c[2], 1.0, 1e-10) << c[0];
  EXPECT_EQ(regularized_upper_gamma(2, 0), 1.0);
  EXPECT_TRUE(std::isnan(regularized_upper_gamma(0, 1)));
}

}  // namespace
}  // namespace flotilla::verify
