#include "verify/video/scale_estimator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flotilla::video {
namespace {

constexpr double kInlierFraction = 0.15;  // samples this far from the median count towards the mean

}  // namespace

void ScaleEstimator::add_long_axis_px(double long_axis_px) {
  if (!std::isfinite(long_axis_px) || long_axis_px <= 0.0) return;
  if (seen_++ % stride_ != 0) return;
  samples_.push_back(long_axis_px);
  if (samples_.size() >= std::max<size_t>(2, max_samples_)) {
    for (size_t i = 0; 2 * i < samples_.size(); ++i) samples_[i] = samples_[2 * i];
    samples_.resize((samples_.size() + 1) / 2);
    stride_ *= 2;
  }
}

std::optional<double> ScaleEstimator::long_axis_px() const {
  if (samples_.empty()) return std::nullopt;
  std::vector<double> sorted = samples_;
  const size_t mid = sorted.size() / 2;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(mid), sorted.end());
  const double median = sorted[mid];
  double sum = 0.0;
  size_t n = 0;
  for (double v : samples_) {
    if (std::abs(v - median) <= kInlierFraction * median) {
      sum += v;
      ++n;
    }
  }
  return sum / static_cast<double>(n);  // n >= 1: the median itself is an inlier
}

ScaleEstimator::Spread ScaleEstimator::spread() const {
  Spread out;
  if (samples_.empty()) return out;
  std::vector<double> sorted = samples_;
  std::sort(sorted.begin(), sorted.end());
  const auto at = [&](double q) {
    return sorted[static_cast<size_t>(q * static_cast<double>(sorted.size() - 1))];
  };
  const double median = at(0.5);
  out.iqr_fraction = (at(0.75) - at(0.25)) / median;
  const auto inliers = std::count_if(sorted.begin(), sorted.end(), [&](double v) {
    return std::abs(v - median) <= kInlierFraction * median;
  });
  out.inlier_fraction = static_cast<double>(inliers) / static_cast<double>(sorted.size());
  return out;
}

std::string ScaleEstimator::distrust() const {
  const Spread s = spread();
  if (s.iqr_fraction <= kMaxIqrFraction && s.inlier_fraction >= kMinInlierFraction) return "";
  char text[256];
  std::snprintf(
      text, sizeof text,
      "the boats' measured lengths spread widely (interquartile range %.1f %% of the median, %.1f %% "
      "of them within 15 %% of it): the estimated scale may be off by several %%; give --px-per-m",
      100.0 * s.iqr_fraction, 100.0 * s.inlier_fraction);
  return text;
}

std::optional<double> ScaleEstimator::px_per_m(double boat_length_m) const {
  const auto median = long_axis_px();
  if (!median || !(boat_length_m > 0.0)) return std::nullopt;
  return *median / boat_length_m;
}

}  // namespace flotilla::video
