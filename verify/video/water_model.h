// The water of one overhead frame, modelled from that frame alone: its local colour (a median over many boat
// lengths, so that vignetting, sun gradients, other water colours and slow camera drift follow the picture
// while boats, a few percent of any window, do not pull it) and how much it varies (the robust spread of
// each channel's relative difference from that colour, which sets what "differs from the water" means).
// Being spatial, not temporal, it cannot swallow a boat that holds station.
#pragma once

#include <array>
#include <vector>

#include <opencv2/core.hpp>

namespace flotilla::video {

class WaterModel {
 public:
  /// Fits the model to `frame_bgr` (CV_8UC3). `boat_length_px` sizes the median window (eight boat lengths,
  /// at least a quarter of the frame's short side); 0 = unknown, then half of the short side.
  void fit(const cv::Mat& frame_bgr, double boat_length_px);

  /// The subsampling step between the frame and small() (4 for frames of 128 px and more, else 1).
  [[nodiscard]] int step() const { return step_; }
  /// The frame, subsampled by step() (nearest pixel: values stay pure, so their noise is the frame's).
  [[nodiscard]] const cv::Mat& small() const { return small_; }
  /// The local water colour at each pixel of small(), CV_8UC3.
  [[nodiscard]] const cv::Mat& small_water() const { return small_water_; }
  /// The local water colour of a full-resolution rectangle of the frame, CV_8UC3 of its size.
  void water_in(const cv::Rect& rect_px, cv::Mat& out) const;
  /// Per channel (B, G, R): robust standard deviation of (pixel / water - 1) over the frame.
  [[nodiscard]] cv::Vec3f spread() const { return spread_; }
  /// The median water colour of the whole frame.
  [[nodiscard]] cv::Vec3b median_bgr() const { return median_; }

 private:
  int step_ = 1;
  cv::Mat small_;
  cv::Mat tiny_;
  cv::Mat tiny_water_;
  cv::Mat small_water_;
  cv::Vec3f spread_{0.01f, 0.01f, 0.01f};
  cv::Vec3b median_{0, 0, 0};
  std::array<std::vector<float>, 3> diffs_;  ///< scratch for the spread
  std::array<std::vector<float>, 3> levels_;
};

/// The relative difference of a pixel from the water, per channel: pixel / max(water, 8) - 1.
inline cv::Vec3f relative_difference(const uint8_t* bgr, const uint8_t* water_bgr) {
  cv::Vec3f r;
  for (int c = 0; c < 3; ++c) {
    const float w = water_bgr[c] < 8 ? 8.0f : static_cast<float>(water_bgr[c]);
    r[c] = static_cast<float>(bgr[c]) / w - 1.0f;
  }
  return r;
}

}  // namespace flotilla::video
