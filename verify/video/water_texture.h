// Seeded, slowly moving water texture for the synthetic overhead video.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace flotilla::video {

/// Two layers of smooth value noise sliding in different directions over a base colour (blue-green unless
/// given).
/// Deterministic for a given seed; painting a frame costs a few whole-image operations (no per-pixel noise).
class WaterTexture {
 public:
  /// A texture for `width_px` x `height_px` frames. `amplitude` is the peak brightness swing (0..255 levels);
  /// `feature_px` the typical size of a ripple.
  WaterTexture(int width_px, int height_px, uint64_t seed, double amplitude, double feature_px,
               const cv::Scalar& base_bgr = default_bgr());

  /// Overwrites `frame_bgr` (resized to the texture size, CV_8UC3) with the water surface at `t_s`.
  void paint(cv::Mat& frame_bgr, double t_s) const;

  /// The default water colour, BGR: blue-green.
  static cv::Scalar default_bgr() { return cv::Scalar(150, 118, 62); }
  /// The mean water colour, BGR.
  [[nodiscard]] cv::Scalar base_bgr() const { return base_; }

 private:
  int width_px_;
  int height_px_;
  int margin_px_;
  double amplitude_;
  cv::Scalar base_;
  cv::Mat layer_a_;  ///< CV_8UC1, (width + 2 margin) x (height + 2 margin)
  cv::Mat layer_b_;
};

}  // namespace flotilla::video
