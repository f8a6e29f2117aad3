#pragma once
// A Gaussian mixture over a few continuous variables, fitted to weighted points by expectation-maximisation
// (Dempster, Laird & Rubin 1977), as the cross-entropy method with Gaussian mixtures uses it (Kurtz & Song,
// "Cross-entropy-based adaptive importance sampling using Gaussian mixture", Structural Safety 42, 2013;
// Geyer, Papaioannou & Straub, Structural Safety 76, 2019). Plain vectors in the interface keep Eigen out of
// the headers that include this one.

#include <cstddef>
#include <vector>

namespace flotilla::verify {

/// One component: its mixture weight, mean (d values) and covariance (d x d, row-major).
struct GaussianComponent {
  double weight = 1.0;
  std::vector<double> mean;
  std::vector<double> covariance;
};

/// A mixture is its components; their weights sum to 1.
using GaussianMixture = std::vector<GaussianComponent>;

/// Weighted maximum-likelihood fit of `components` (>= 1) Gaussians to `points` (each of the same dimension
/// d) with weights `weights` (>= 0, not all 0). Deterministic: the points are first split into `components`
/// groups of equal weight along the principal axis of their weighted covariance, then EM runs to convergence.
/// Each component's covariance is shrunk toward the components' weighted average covariance as if it had
/// `shrinkage` more points (a component with few effective points, 1 / sum of squared normalised weights,
/// would otherwise collapse onto them), and `floor` (d values) is
/// added to the diagonal so every covariance is positive definite. Components left with no weight are
/// dropped. Returns an empty mixture when the points do not allow a fit (none, or d = 0).
GaussianMixture fit_gaussian_mixture(const std::vector<std::vector<double>>& points,
                                     const std::vector<double>& weights, size_t components,
                                     const std::vector<double>& floor, double shrinkage = 4.0);

/// log of the mixture's density at `x` (d values); -infinity when a covariance is not positive definite.
double gaussian_mixture_log_pdf(const GaussianMixture& mixture, const std::vector<double>& x);

/// A draw from the mixture: `u` in [0, 1) picks the component by weight, and `standard_normals` (d draws of
/// N(0, 1)) are mapped through its mean and the Cholesky factor of its covariance.
std::vector<double> gaussian_mixture_draw(const GaussianMixture& mixture, double u,
                                          const std::vector<double>& standard_normals);

/// True when every covariance is symmetric and positive definite, every weight is in (0, 1], the weights sum
/// to 1 (within 1e-9) and every size matches `dimension`.
bool gaussian_mixture_valid(const GaussianMixture& mixture, size_t dimension);

}  // namespace flotilla::verify
