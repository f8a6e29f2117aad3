#pragma once
// Special functions behind the exact binomial intervals and the Wald tests: the regularized incomplete beta
// function, its inverse, the standard normal CDF and quantile, and the chi-square tail (incomplete gamma).

namespace flotilla::verify {

/// The regularized incomplete beta function I_x(a, b) = B(x; a, b) / B(a, b), evaluated with Lentz's
/// continued fraction (and the symmetry I_x(a, b) = 1 - I_{1-x}(b, a) where that converges faster).
/// Accurate to about 1e-13 relative for a, b up to a few thousand.
/// Returns NaN if a <= 0, b <= 0 or x is outside [0, 1] (a broken precondition, not user input).
/// @see inverse_regularized_incomplete_beta
double regularized_incomplete_beta(double a, double b, double x);

/// The x in [0, 1] with I_x(a, b) = p, found by Newton steps safeguarded by bisection inside a bracket that
/// always contains the root (so it cannot diverge). Returns 0 for p = 0 and 1 for p = 1.
/// Returns NaN if a <= 0, b <= 0 or p is outside [0, 1].
/// @see regularized_incomplete_beta
double inverse_regularized_incomplete_beta(double a, double b, double p);

/// The standard normal cumulative distribution function Phi(z), via std::erfc (accurate in both tails).
double normal_cdf(double z);

/// The upper-tail probability 1 - Phi(z) without cancellation, via std::erfc.
double normal_upper_tail(double z);

/// The standard normal quantile Phi^{-1}(p): Abramowitz-Stegun 26.2.23 as a start, refined by safeguarded
/// Newton steps on normal_cdf to full double precision. Returns -inf for p = 0, +inf for p = 1 and NaN if p
/// is outside [0, 1].
double normal_quantile(double p);

/// The regularized upper incomplete gamma function Q(a, x) = Gamma(a, x) / Gamma(a): a series for x < a + 1,
/// Lentz's continued fraction above. Returns NaN if a <= 0 or x < 0.
double regularized_upper_gamma(double a, double x);

/// P(X >= x) for X chi-square with the given degrees of freedom (> 0): the likelihood-ratio test's p-value.
double chi_square_upper_tail(double x, double degrees_of_freedom);

}  // namespace flotilla::verify
