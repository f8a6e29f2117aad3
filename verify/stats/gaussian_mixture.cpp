#include "verify/stats/gaussian_mixture.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace flotilla::verify {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr int kMaxIterations = 200;
constexpr double kTolerance = 1e-10;  // change of the mean weighted log-likelihood that ends EM
constexpr double kLogTwoPi = 1.8378770664093453;

VectorXd to_vector(const std::vector<double>& v) {
  return Eigen::Map<const VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

MatrixXd to_matrix(const std::vector<double>& v, size_t d) {
  const auto n = static_cast<Eigen::Index>(d);
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(v.data(), n,
                                                                                                  n);
}

std::vector<double> to_std(const MatrixXd& m) {
  std::vector<double> out;
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) out.push_back(m(r, c));
  return out;
}

// A component ready for densities: its log weight, mean, Cholesky factor and log determinant.
struct Prepared {
  double log_weight = 0;
  VectorXd mean;
  Eigen::LLT<MatrixXd> llt;
  double log_det = 0;
  bool ok = false;
};

Prepared prepare(double weight, const VectorXd& mean, const MatrixXd& cov) {
  Prepared p;
  p.log_weight = std::log(weight);
  p.mean = mean;
  p.llt.compute(cov);
  p.ok = weight > 0 && p.llt.info() == Eigen::Success;
  if (p.ok) p.log_det = 2 * p.llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
  return p;
}

double log_density(const Prepared& p, const VectorXd& x) {
  if (!p.ok) return -std::numeric_limits<double>::infinity();
  const VectorXd z = p.llt.matrixL().solve(x - p.mean);
  return p.log_weight - 0.5 * (z.squaredNorm() + p.log_det + static_cast<double>(x.size()) * kLogTwoPi);
}

double log_sum_exp(const std::vector<double>& v) {
  const double top = *std::max_element(v.begin(), v.end());
  if (!std::isfinite(top)) return top;
  double s = 0;
  for (double x : v) s += std::exp(x - top);
  return top + std::log(s);
}

}  // namespace

GaussianMixture fit_gaussian_mixture(const std::vector<std::vector<double>>& points,
                                     const std::vector<double>& weights, size_t components,
                                     const std::vector<double>& floor, double shrinkage) {
  const size_t n = points.size();
  if (n == 0 || points[0].empty() || weights.size() != n || components == 0) return {};
  const size_t d = points[0].size();
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  if (!(total > 0) || floor.size() != d) return {};
  MatrixXd x(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(d));
  for (size_t i = 0; i < n; ++i) x.row(static_cast<Eigen::Index>(i)) = to_vector(points[i]).transpose();
  const VectorXd w = to_vector(weights) / total;
  const MatrixXd ridge = to_vector(floor).asDiagonal();

  const VectorXd pooled_mean = x.transpose() * w;
  const MatrixXd centred = x.rowwise() - pooled_mean.transpose();
  const MatrixXd pooled = centred.transpose() * w.asDiagonal() * centred;
  const double effective_points = 1.0 / w.squaredNorm();

  // Start: groups of equal weight along the principal axis (the two sides of a two-sided failure region).
  Eigen::SelfAdjointEigenSolver<MatrixXd> eigen(pooled);
  const VectorXd axis = eigen.eigenvectors().col(static_cast<Eigen::Index>(d) - 1);
  const VectorXd projection = centred * axis;
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return projection(static_cast<Eigen::Index>(a)) < projection(static_cast<Eigen::Index>(b));
  });
  const auto k_count = static_cast<Eigen::Index>(components);
  MatrixXd resp = MatrixXd::Zero(static_cast<Eigen::Index>(n), k_count);
  double cumulative = 0;
  for (size_t i : order) {
    const auto row = static_cast<Eigen::Index>(i);
    const auto group = std::min<Eigen::Index>(
        k_count - 1, static_cast<Eigen::Index>(cumulative * static_cast<double>(components)));
    resp(row, group) = 1;
    cumulative += w(row);
  }

  std::vector<double> mix(components);
  std::vector<VectorXd> means(components);
  std::vector<MatrixXd> covs(components);
  double last = -std::numeric_limits<double>::infinity();
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    // M step. Each covariance is shrunk toward the components' mass-weighted average (the "tied"
    // covariance): the pooled one would add the spread between the components (both sides of a two-sided
    // region) to each.
    std::vector<MatrixXd> own(components);
    MatrixXd tied = MatrixXd::Zero(static_cast<Eigen::Index>(d), static_cast<Eigen::Index>(d));
    for (size_t k = 0; k < components; ++k) {
      const VectorXd rw = resp.col(static_cast<Eigen::Index>(k)).cwiseProduct(w);
      const double mass = rw.sum();
      mix[k] = mass;
      if (!(mass > 0)) continue;
      means[k] = x.transpose() * rw / mass;
      const MatrixXd c = x.rowwise() - means[k].transpose();
      own[k] = c.transpose() * rw.asDiagonal() * c / mass;
      tied += mass * own[k];
    }
    for (size_t k = 0; k < components; ++k) {
      if (!(mix[k] > 0)) continue;
      const double points_k = effective_points * mix[k];
      const MatrixXd shrunk = (points_k * own[k] + shrinkage * tied) / (points_k + shrinkage) + ridge;
      covs[k] = 0.5 * (shrunk + shrunk.transpose());  // exactly symmetric, so it survives a text round trip
    }
    // E step.
    std::vector<Prepared> prepared;
    for (size_t k = 0; k < components; ++k)
      prepared.push_back(mix[k] > 0 ? prepare(mix[k], means[k], covs[k]) : Prepared{});
    double likelihood = 0;
    std::vector<double> logs(components);
    for (size_t i = 0; i < n; ++i) {
      const auto row = static_cast<Eigen::Index>(i);
      const VectorXd xi = x.row(row).transpose();
      for (size_t k = 0; k < components; ++k) logs[k] = log_density(prepared[k], xi);
      const double all = log_sum_exp(logs);
      for (size_t k = 0; k < components; ++k)
        resp(row, static_cast<Eigen::Index>(k)) = std::isfinite(all) ? std::exp(logs[k] - all) : 0.0;
      if (std::isfinite(all)) likelihood += w(row) * all;
    }
    if (std::fabs(likelihood - last) < kTolerance * (1 + std::fabs(likelihood))) break;
    last = likelihood;
  }

  GaussianMixture out;
  double kept = 0;
  for (size_t k = 0; k < components; ++k) {
    if (!(mix[k] > 1e-12) || !prepare(mix[k], means[k], covs[k]).ok) continue;
    std::vector<double> mean(means[k].data(), means[k].data() + d);
    out.push_back(GaussianComponent{mix[k], std::move(mean), to_std(covs[k])});
    kept += mix[k];
  }
  for (GaussianComponent& c : out) c.weight /= kept;
  return out;
}

double gaussian_mixture_log_pdf(const GaussianMixture& mixture, const std::vector<double>& x) {
  if (mixture.empty()) return -std::numeric_limits<double>::infinity();
  const VectorXd v = to_vector(x);
  std::vector<double> logs;
  for (const GaussianComponent& c : mixture)
    logs.push_back(log_density(prepare(c.weight, to_vector(c.mean), to_matrix(c.covariance, x.size())), v));
  return log_sum_exp(logs);
}

std::vector<double> gaussian_mixture_draw(const GaussianMixture& mixture, double u,
                                          const std::vector<double>& standard_normals) {
  size_t k = 0;
  double cumulative = mixture[0].weight;
  while (u >= cumulative && k + 1 < mixture.size()) cumulative += mixture[++k].weight;
  const GaussianComponent& c = mixture[k];
  const size_t d = c.mean.size();
  const Eigen::LLT<MatrixXd> llt(to_matrix(c.covariance, d));
  const VectorXd x = to_vector(c.mean) + llt.matrixL() * to_vector(standard_normals);
  return {x.data(), x.data() + d};
}

bool gaussian_mixture_valid(const GaussianMixture& mixture, size_t dimension) {
  if (mixture.empty() || dimension == 0) return false;
  double sum = 0;
  for (const GaussianComponent& c : mixture) {
    if (!(c.weight > 0 && c.weight <= 1) || c.mean.size() != dimension ||
        c.covariance.size() != dimension * dimension)
      return false;
    for (double v : c.mean)
      if (!std::isfinite(v)) return false;
    const MatrixXd cov = to_matrix(c.covariance, dimension);
    if (!cov.allFinite()) return false;
    if (!(cov - cov.transpose()).isZero(1e-12 * (1 + cov.cwiseAbs().maxCoeff()))) return false;
    if (Eigen::LLT<MatrixXd>(cov).info() != Eigen::Success) return false;
    sum += c.weight;
  }
  return std::fabs(sum - 1) <= 1e-9;
}

}  // namespace flotilla::verify
