#include "verify/video/water_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace flotilla::video {
namespace {

constexpr int kTinyStep = 4;  // small() -> the image the median runs on
constexpr double kWindowBoatLengths = 8.0;
constexpr float kMinSpread = 0.004f;  // a perfectly flat synthetic water still has quantisation

int odd_at_least(int k, int lo, int hi) {
  k = std::clamp(k, lo, std::max(lo, hi));
  return k % 2 == 1 ? k : k - 1 >= lo ? k - 1 : k + 1;
}

/// The median of `values` (modified).
float median_of(std::vector<float>& values) {
  if (values.empty()) return 0.0f;
  auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace

void WaterModel::fit(const cv::Mat& frame_bgr, double boat_length_px) {
  step_ = std::min(frame_bgr.cols, frame_bgr.rows) >= 128 ? 4 : 1;
  cv::resize(frame_bgr, small_, cv::Size(frame_bgr.cols / step_, frame_bgr.rows / step_), 0, 0,
             cv::INTER_NEAREST);
  const int tiny_step = std::min(small_.cols, small_.rows) >= 64 ? kTinyStep : 1;
  cv::resize(small_, tiny_, cv::Size(small_.cols / tiny_step, small_.rows / tiny_step), 0, 0, cv::INTER_AREA);
  const double cell_px = static_cast<double>(step_ * tiny_step);
  // At least a quarter of the frame (half while the boats' size is unknown): a window a boat, a group of
  // boats or a dock could fill half of would take them for water.
  const double short_side = std::min(frame_bgr.cols, frame_bgr.rows);
  const double window_px = boat_length_px > 0.0
                               ? std::max(kWindowBoatLengths * boat_length_px, short_side / 4.0)
                               : short_side / 2.0;
  // medianBlur takes odd apertures up to 255 on 8-bit images; the window never exceeds the image.
  const int k = odd_at_least(static_cast<int>(std::lround(window_px / cell_px)), 3,
                             std::min({tiny_.cols, tiny_.rows, 255}));
  if (std::min(tiny_.cols, tiny_.rows) >= 3) {
    cv::medianBlur(tiny_, tiny_water_, k);
  } else {
    tiny_water_ = tiny_.clone();
  }
  cv::resize(tiny_water_, small_water_, small_.size(), 0, 0, cv::INTER_LINEAR);

  // Median colour and per-channel robust spread (1.4826 x the median absolute relative difference), from
  // a regular sample of small() of at most about 8000 pixels (plenty for a median, and cheap per frame).
  const int stride = std::max(1, static_cast<int>(std::sqrt(small_.total() / 8000.0)));
  for (int c = 0; c < 3; ++c) {
    diffs_[static_cast<size_t>(c)].clear();
    levels_[static_cast<size_t>(c)].clear();
  }
  auto& diffs = diffs_;
  auto& levels = levels_;
  for (int y = 0; y < small_.rows; y += stride) {
    const uint8_t* p = small_.ptr<uint8_t>(y);
    const uint8_t* w = small_water_.ptr<uint8_t>(y);
    for (int x = 0; x < small_.cols; x += stride) {
      const cv::Vec3f r = relative_difference(p + 3 * x, w + 3 * x);
      for (int c = 0; c < 3; ++c) {
        diffs[static_cast<size_t>(c)].push_back(std::abs(r[c]));
        levels[static_cast<size_t>(c)].push_back(p[3 * x + c]);
      }
    }
  }
  for (int c = 0; c < 3; ++c) {
    spread_[c] = std::max(kMinSpread, 1.4826f * median_of(diffs[static_cast<size_t>(c)]));
    median_[c] = static_cast<uint8_t>(median_of(levels[static_cast<size_t>(c)]));
  }
}

void WaterModel::water_in(const cv::Rect& rect_px, cv::Mat& out) const {
  // The small() cells covering the rectangle, upsampled, then cropped to it.
  const int x0 = rect_px.x / step_;
  const int y0 = rect_px.y / step_;
  const int x1 = std::min(small_water_.cols, (rect_px.br().x + step_ - 1) / step_);
  const int y1 = std::min(small_water_.rows, (rect_px.br().y + step_ - 1) / step_);
  const cv::Rect cells(x0, y0, std::max(1, x1 - x0), std::max(1, y1 - y0));
  cv::Mat up;
  cv::resize(small_water_(cells & cv::Rect(0, 0, small_water_.cols, small_water_.rows)), up,
             cv::Size(cells.width * step_, cells.height * step_), 0, 0, cv::INTER_LINEAR);
  // Frames whose size is not a multiple of step() have a last partial cell: pad by repeating the edge.
  const int need_w = rect_px.x - x0 * step_ + rect_px.width;
  const int need_h = rect_px.y - y0 * step_ + rect_px.height;
  if (up.cols < need_w || up.rows < need_h) {
    cv::copyMakeBorder(up, up, 0, std::max(0, need_h - up.rows), 0, std::max(0, need_w - up.cols),
                       cv::BORDER_REPLICATE);
  }
  up(cv::Rect(rect_px.x - x0 * step_, rect_px.y - y0 * step_, rect_px.width, rect_px.height)).copyTo(out);
}

}  // namespace flotilla::video
