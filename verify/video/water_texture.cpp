#include "verify/video/water_texture.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace flotilla::video {
namespace {

/// Smooth noise: uniform random values on a coarse grid, upsampled with bicubic interpolation and stretched.
cv::Mat smooth_noise(cv::RNG& rng, int width_px, int height_px, double feature_px) {
  const int cols = std::max(2, static_cast<int>(std::ceil(width_px / feature_px)) + 1);
  const int rows = std::max(2, static_cast<int>(std::ceil(height_px / feature_px)) + 1);
  cv::Mat coarse(rows, cols, CV_32FC1);
  rng.fill(coarse, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::Mat fine;
  cv::resize(coarse, fine, cv::Size(width_px, height_px), 0, 0, cv::INTER_CUBIC);
  cv::Mat out;
  cv::normalize(fine, fine, 0.0, 255.0, cv::NORM_MINMAX);
  fine.convertTo(out, CV_8UC1);
  return out;
}

/// A triangle wave in [0, span]: the texture window slides back and forth, never jumping.
int ping_pong(double position, int span) {
  if (span <= 0) return 0;
  const double period = 2.0 * span;
  double p = std::fmod(position, period);
  if (p < 0) p += period;
  return static_cast<int>(p <= span ? p : period - p);
}

}  // namespace

WaterTexture::WaterTexture(int width_px, int height_px, uint64_t seed, double amplitude, double feature_px,
                           const cv::Scalar& base_bgr)
    : width_px_(width_px), height_px_(height_px), amplitude_(amplitude), base_(base_bgr) {
  margin_px_ = std::max(16, std::min(width_px, height_px) / 8);
  cv::RNG rng(seed ? seed : 1);
  layer_a_ = smooth_noise(rng, width_px + 2 * margin_px_, height_px + 2 * margin_px_, feature_px);
  layer_b_ = smooth_noise(rng, width_px + 2 * margin_px_, height_px + 2 * margin_px_, feature_px * 0.6);
}

void WaterTexture::paint(cv::Mat& frame_bgr, double t_s) const {
  const int span = 2 * margin_px_;
  const cv::Rect roi_a(ping_pong(3.0 * t_s, span), ping_pong(1.7 * t_s + 5, span), width_px_, height_px_);
  const cv::Rect roi_b(ping_pong(-2.1 * t_s + 11, span), ping_pong(2.9 * t_s + 3, span), width_px_,
                       height_px_);
  cv::Mat mixed;
  cv::addWeighted(layer_a_(roi_a), 0.5, layer_b_(roi_b), 0.5, 0.0, mixed);
  cv::Mat mixed_bgr;
  cv::cvtColor(mixed, mixed_bgr, cv::COLOR_GRAY2BGR);
  // value 128 -> base colour; 0 / 255 -> base -/+ amplitude.
  const double gain = amplitude_ / 128.0;
  const cv::Scalar base = base_;
  mixed_bgr.convertTo(frame_bgr, CV_8UC3, gain, 0.0);
  const double shift = -128.0 * gain;
  cv::add(frame_bgr, cv::Scalar(base[0] + shift, base[1] + shift, base[2] + shift), frame_bgr);
}

}  // namespace flotilla::video
