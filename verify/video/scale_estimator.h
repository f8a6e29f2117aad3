// Metric scale of an overhead video from the known boat length: a robust average of the long axis of
// single-boat blobs. The plain median is avoided on purpose: pixel extents are nearly integers, so the median
// sticks to one integer (a 4 % scale error at 22 px). Instead: the mean of the samples within 15 % of the
// median, which keeps the median's robustness to outliers (clipped or merged blobs) and averages the
// quantisation away as boats move and turn.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace flotilla::video {

/// Collects long-axis measurements (pixels) of blobs known to hold one whole boat and turns their robust mean
/// into pixels per metre. Memory is bounded: past `max_samples` every other sample is dropped (a uniformly
/// thinned sample keeps its distribution).
class ScaleEstimator {
 public:
  explicit ScaleEstimator(size_t max_samples = 20000) : max_samples_(max_samples) {}

  /// Adds one measurement; non-positive or non-finite values are ignored.
  void add_long_axis_px(double long_axis_px);
  /// The number of measurements held.
  [[nodiscard]] size_t count() const { return samples_.size(); }
  /// The mean of the long axes within 15 % of their median, pixels; nullopt with no measurements.
  [[nodiscard]] std::optional<double> long_axis_px() const;
  /// Pixels per metre for boats `boat_length_m` long (> 0), or nullopt with no measurements.
  [[nodiscard]] std::optional<double> px_per_m(double boat_length_m) const;

  /// How widely the measurements spread: their interquartile range over the median, and the fraction within
  /// 15 % of the median.
  struct Spread {
    double iqr_fraction = 0.0;
    double inlier_fraction = 1.0;
  };
  [[nodiscard]] Spread spread() const;
  /// Why the estimate is not to be trusted, or empty. On outside footage (docs/VIDEO.md) every clip read
  /// within 2.1 % had an IQR under 4.5 % of the median and 99.6 % of its lengths inliers; the two that read
  /// -2.3 % and -6.9 % (a hull as bright as the water, 5 px wide, whose tips come and go) had 8-19 % and
  /// 75-89 %. Flagged past kMaxIqrFraction or under kMinInlierFraction.
  [[nodiscard]] std::string distrust() const;
  static constexpr double kMaxIqrFraction = 0.06;
  static constexpr double kMinInlierFraction = 0.95;

 private:
  size_t max_samples_;
  size_t stride_ = 1;
  size_t seen_ = 0;
  std::vector<double> samples_;
};

}  // namespace flotilla::video
