#include "verify/stats/special_functions.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace flotilla::verify {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTiny = 1e-300;
constexpr double kEpsilon = 1e-16;
constexpr int kMaxContinuedFractionTerms = 10000;
constexpr int kMaxRootIterations = 400;

/// ln B(a, b) via lgamma.
double log_beta(double a, double b) {
  return std::lgamma(a) + std::lgamma(b) - std::lgamma(a + b);
}

/// The continued fraction for I_x(a, b) (without the front factor), modified Lentz's method.
double beta_continued_fraction(double a, double b, double x) {
  const double qab = a + b;
  const double qap = a + 1.0;
  const double qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= kMaxContinuedFractionTerms; ++m) {
    const double m2 = 2.0 * m;
    // Even step.
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    // Odd step.
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < kEpsilon) break;
  }
  return h;
}

/// The density of Beta(a, b) at x in (0, 1).
double beta_density(double a, double b, double x) {
  return std::exp((a - 1.0) * std::log(x) + (b - 1.0) * std::log1p(-x) - log_beta(a, b));
}

}  // namespace

double regularized_incomplete_beta(double a, double b, double x) {
  if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0) || !(x <= 1.0)) return kNaN;
  if (x == 0.0) return 0.0;
  if (x == 1.0) return 1.0;
  const double log_front = a * std::log(x) + b * std::log1p(-x) - log_beta(a, b);
  if (x < (a + 1.0) / (a + b + 2.0)) {
    return std::exp(log_front) * beta_continued_fraction(a, b, x) / a;
  }
  return 1.0 - std::exp(log_front) * beta_continued_fraction(b, a, 1.0 - x) / b;
}

double inverse_regularized_incomplete_beta(double a, double b, double p) {
  if (!(a > 0.0) || !(b > 0.0) || !(p >= 0.0) || !(p <= 1.0)) return kNaN;
  if (p == 0.0) return 0.0;
  if (p == 1.0) return 1.0;
  // f(x) = I_x(a, b) - p is increasing on [0, 1]; keep a bracket [lo, hi] with f(lo) < 0 < f(hi).
  double lo = 0.0;
  double hi = 1.0;
  double x = a / (a + b);
  for (int i = 0; i < kMaxRootIterations; ++i) {
    const double f = regularized_incomplete_beta(a, b, x) - p;
    if (f == 0.0) return x;
    if (f < 0.0) {
      lo = x;
    } else {
      hi = x;
    }
    if (hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * x) break;
    const double density = beta_density(a, b, x);
    double next = (density > 0.0 && std::isfinite(density)) ? x - f / density : kNaN;
    // Newton is only trusted when it stays strictly inside the bracket; otherwise bisect (geometric mean near
    // 0 so that tiny quantiles, e.g. 1e-20, are reached in few steps).
    if (!(next > lo && next < hi)) {
      if (lo == 0.0) {
        // Nothing below the root seen yet: shrink towards 0 by squaring, so that roots as small as 1e-300
        // (tiny a) are reached in a few steps.
        constexpr double kSmallest = std::numeric_limits<double>::min();
        if (hi <= kSmallest) return hi;
        next = std::max(hi < 0.5 ? hi * hi : 0.5 * hi, kSmallest);
      } else {
        next = (hi / lo > 1e3) ? std::sqrt(lo * hi) : 0.5 * (lo + hi);
      }
    }
    if (std::fabs(next - x) <= 1e-15 * x) return next;
    x = next;
  }
  return x;
}

double normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

double normal_upper_tail(double z) {
  return 0.5 * std::erfc(z / std::sqrt(2.0));
}

double normal_quantile(double p) {
  if (!(p >= 0.0) || !(p <= 1.0)) return kNaN;
  if (p == 0.0) return -std::numeric_limits<double>::infinity();
  if (p == 1.0) return std::numeric_limits<double>::infinity();
  if (p > 0.5) return -normal_quantile(1.0 - p);
  if (p == 0.5) return 0.0;
  // Abramowitz-Stegun 26.2.23 (absolute error < 4.5e-4) for the lower tail.
  const double t = std::sqrt(-2.0 * std::log(p));
  double z = -(t - (2.515517 + 0.802853 * t + 0.010328 * t * t) /
                       (1.0 + 1.432788 * t + 0.189269 * t * t + 0.001308 * t * t * t));
  // Newton on log Phi(z) = log p: well-conditioned even deep in the tail. Bracket [-40, 0] holds the root.
  double lo = -40.0;
  double hi = 0.0;
  const double log_p = std::log(p);
  for (int i = 0; i < 100; ++i) {
    const double cdf = normal_cdf(z);
    const double g = std::log(cdf) - log_p;
    if (g == 0.0) break;
    if (g < 0.0) {
      lo = z;
    } else {
      hi = z;
    }
    const double density = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
    double next = z - g * cdf / density;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - z) <= 1e-16 * std::fabs(z)) {
      z = next;
      break;
    }
    z = next;
  }
  return z;
}

double regularized_upper_gamma(double a, double x) {
  if (!(a > 0) || !(x >= 0)) return kNaN;
  if (x == 0) return 1.0;
  const double log_prefix = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1) {
    // Series for the lower function P(a, x) = e^-x x^a / Gamma(a) * sum x^n / (a (a+1) ... (a+n)).
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < kMaxContinuedFractionTerms; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::abs(term) < std::abs(sum) * kEpsilon) break;
    }
    return std::clamp(1.0 - sum * std::exp(log_prefix), 0.0, 1.0);
  }
  // Lentz's continued fraction for Q(a, x) (converges fast for x > a + 1).
  double b = x + 1 - a, c = 1 / kTiny, d = 1 / b, h = d;
  for (int n = 1; n < kMaxContinuedFractionTerms; ++n) {
    const double an = -n * (n - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1) < kEpsilon) break;
  }
  return std::clamp(std::exp(log_prefix) * h, 0.0, 1.0);
}

double chi_square_upper_tail(double x, double degrees_of_freedom) {
  return regularized_upper_gamma(degrees_of_freedom / 2, std::max(0.0, x) / 2);
}

}  // namespace flotilla::verify
