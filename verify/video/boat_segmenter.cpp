#include "verify/video/boat_segmenter.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "verify/video/hull_length.h"

namespace flotilla::video {
namespace {

/// Merges overlapping rectangles until none overlap.
void merge_overlapping(std::vector<cv::Rect>& rects) {
  bool merged = true;
  while (merged) {
    merged = false;
    for (size_t i = 0; i < rects.size() && !merged; ++i) {
      for (size_t j = i + 1; j < rects.size(); ++j) {
        if ((rects[i] & rects[j]).area() > 0) {
          rects[i] |= rects[j];
          rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
          break;
        }
      }
    }
  }
}

/// Fills the holes of every region of `mask` (CV_8UC1, 0/255).
void fill_holes(cv::Mat& mask) {
  std::vector<std::vector<cv::Point>> outlines;
  cv::findContours(mask, outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  cv::drawContours(mask, outlines, -1, cv::Scalar(255), cv::FILLED);
}

constexpr int kRegrowPx = 2;  // the opened region is grown back this far into the pixels the rule took
constexpr int kMarginPx = kRegrowPx + 2;

/// The sub-pixel length (hull_length.h) of component `label` of `labels` (window coordinates, bounding box
/// `local`): the component regrown into `raw` (the rule's mask before the opening), the cover of its
/// dominant hull colour read on the frame over `water` (window-sized).
double component_length_px(const cv::Mat& frame, const cv::Rect& window, const cv::Mat& water,
                           const cv::Mat& raw, const cv::Mat& labels, int label, const cv::Rect& local,
                           const PixelRule& rule) {
  const cv::Rect box(local.x - kMarginPx, local.y - kMarginPx, local.width + 2 * kMarginPx,
                     local.height + 2 * kMarginPx);
  if ((box & cv::Rect(0, 0, window.width, window.height)) != box) return 0.0;  // too near the window's edge
  const cv::Mat region = (labels(box) == label);
  // The blob's hull colour: the one most of its outline's pixels lie nearest.
  cv::Mat inner;
  cv::erode(region, inner, cv::Mat());
  std::vector<int> votes(static_cast<size_t>(std::max(1, rule.colour_count())), 0);
  for (int y = 0; y < box.height; ++y) {
    const uint8_t* r = region.ptr<uint8_t>(y);
    const uint8_t* in = inner.ptr<uint8_t>(y);
    const uint8_t* f = frame.ptr<uint8_t>(window.y + box.y + y) + 3 * (window.x + box.x);
    const uint8_t* w = water.ptr<uint8_t>(box.y + y) + 3 * box.x;
    for (int x = 0; x < box.width; ++x) {
      if (r[x] == 0 || in[x] != 0) continue;
      const int k = rule.nearest_colour(f + 3 * x, w + 3 * x);
      if (k >= 0) ++votes[static_cast<size_t>(k)];
    }
  }
  const int colour = static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
  cv::Mat cover(box.size(), CV_32FC1);
  for (int y = 0; y < box.height; ++y) {
    const uint8_t* f = frame.ptr<uint8_t>(window.y + box.y + y) + 3 * (window.x + box.x);
    const uint8_t* w = water.ptr<uint8_t>(box.y + y) + 3 * box.x;
    float* c = cover.ptr<float>(y);
    for (int x = 0; x < box.width; ++x) c[x] = rule.cover(f + 3 * x, w + 3 * x, colour);
  }
  HullLengthOptions options;
  options.regrow_px = kRegrowPx;
  return measure_hull_length_px(cover, region, options, raw(box));
}

}  // namespace

bool BoatSegmenter::learn(const cv::Mat& frame_bgr, const std::vector<Point2>& points_px,
                          const std::vector<cv::Vec3b>& known_bgr) {
  if (frame_bgr.empty() || frame_bgr.type() != CV_8UC3) return false;
  water_.fit(frame_bgr, boat_length_px_);
  double length_px = 0.0;
  HullAppearance learned = learn_hull_appearance(frame_bgr, water_, points_px, options_.pixels, length_px);
  if (learned.colours.empty()) return false;
  // Once the boat's size is known, refit the water with a window of a few boat lengths and learn again.
  boat_length_px_ = length_px;
  water_.fit(frame_bgr, boat_length_px_);
  HullAppearance refined = learn_hull_appearance(frame_bgr, water_, points_px, options_.pixels, length_px);
  appearance_ = refined.colours.empty() ? std::move(learned) : std::move(refined);
  const cv::Vec3b water = water_.median_bgr();
  for (const cv::Vec3b& c : known_bgr) appearance_.colours.push_back(relative_difference(c.val, water.val));
  return true;
}

std::vector<Blob> BoatSegmenter::segment(const cv::Mat& frame_bgr) {
  std::vector<Blob> blobs;
  if (frame_bgr.empty() || frame_bgr.type() != CV_8UC3) return blobs;

  // (1) The water; (2) candidate regions on the subsampled frame.
  water_.fit(frame_bgr, boat_length_px_);
  const PixelRule rule(appearance_, water_.spread(), options_.pixels);
  const cv::Mat& small = water_.small();
  const cv::Mat& small_water = water_.small_water();
  // The rule's first test, a channel differing by min_contrast, vectorised: most pixels are water and stop
  // here.
  cv::absdiff(small, small_water, difference_);
  cv::Mat channels[3];
  cv::split(difference_, channels);
  cv::max(channels[0], channels[1], contrast_);
  cv::max(contrast_, channels[2], contrast_);
  cv::threshold(contrast_, candidates_, options_.pixels.min_contrast - 0.5, 255, cv::THRESH_BINARY);
  for (int y = 0; y < small.rows; ++y) {
    const uint8_t* f = small.ptr<uint8_t>(y);
    const uint8_t* w = small_water.ptr<uint8_t>(y);
    uint8_t* c = candidates_.ptr<uint8_t>(y);
    for (int x = 0; x < small.cols; ++x) {
      if (c[x] != 0 && !rule.is_candidate(f + 3 * x, w + 3 * x, options_.candidate_share_scale)) c[x] = 0;
    }
  }
  if (cv::countNonZero(candidates_) == 0) return blobs;
  cv::dilate(candidates_, candidates_, cv::Mat(), cv::Point(-1, -1), 2);
  cv::Mat labels_small;
  cv::Mat stats_small;
  cv::Mat centroids_small;
  const int n_small =
      cv::connectedComponentsWithStats(candidates_, labels_small, stats_small, centroids_small, 8);
  const int step = water_.step();
  const cv::Rect image(0, 0, frame_bgr.cols, frame_bgr.rows);
  std::vector<cv::Rect> windows;
  for (int i = 1; i < n_small; ++i) {
    const cv::Rect r(stats_small.at<int>(i, cv::CC_STAT_LEFT) * step - step,
                     stats_small.at<int>(i, cv::CC_STAT_TOP) * step - step,
                     (stats_small.at<int>(i, cv::CC_STAT_WIDTH) + 2) * step,
                     (stats_small.at<int>(i, cv::CC_STAT_HEIGHT) + 2) * step);
    windows.push_back(r & image);
  }
  merge_overlapping(windows);

  // (3) Classify each window's pixels, clean up, fill holes, split; (4) the blob rule.
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  cv::Mat binary;
  cv::Mat raw;
  cv::Mat labels;
  cv::Mat stats;
  cv::Mat centroids;
  std::vector<cv::Point> points;
  for (const cv::Rect& window : windows) {
    water_.water_in(window, window_water_);
    binary.create(window.size(), CV_8UC1);
    for (int y = 0; y < window.height; ++y) {
      const uint8_t* f = frame_bgr.ptr<uint8_t>(window.y + y) + 3 * window.x;
      const uint8_t* w = window_water_.ptr<uint8_t>(y);
      uint8_t* b = binary.ptr<uint8_t>(y);
      for (int x = 0; x < window.width; ++x) b[x] = rule.is_boat(f + 3 * x, w + 3 * x) ? 255 : 0;
    }
    // Holes are filled first too: the thin rim of hull around a deck marker would not survive the opening.
    fill_holes(binary);
    binary.copyTo(raw);
    cv::morphologyEx(binary, binary, cv::MORPH_OPEN, kernel);
    cv::morphologyEx(binary, binary, cv::MORPH_CLOSE, kernel);
    fill_holes(binary);
    const int n = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8);
    for (int i = 1; i < n; ++i) {
      const double area = stats.at<int>(i, cv::CC_STAT_AREA);
      if (area < options_.min_area_px) continue;
      const cv::Rect local(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                           stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
      Blob b;
      b.mask = (labels(local) == i);
      b.bbox_px = local + window.tl();
      b.area_px = area;
      b.touches_border = b.bbox_px.x == 0 || b.bbox_px.y == 0 || b.bbox_px.br().x == frame_bgr.cols ||
                         b.bbox_px.br().y == frame_bgr.rows;
      const cv::Moments m = cv::moments(b.mask, /* binaryImage = */ true);
      b.centroid_px = {b.bbox_px.x + m.m10 / m.m00, b.bbox_px.y + m.m01 / m.m00};
      cv::findNonZero(b.mask, points);
      const cv::RotatedRect rect = cv::minAreaRect(points);
      b.long_axis_px = std::max(rect.size.width, rect.size.height) + 1.0;
      b.short_axis_px = std::min(rect.size.width, rect.size.height) + 1.0;
      b.angle_deg = rect.angle;
      if (area / (b.long_axis_px * b.short_axis_px) < options_.min_fill) continue;
      if (b.long_axis_px / b.short_axis_px > options_.max_aspect) continue;
      if (expected_area_px_ > 0.0 && !b.touches_border &&
          (area < options_.min_area_ratio * expected_area_px_ ||
           area > options_.max_area_ratio * expected_area_px_)) {
        continue;
      }
      b.length_px = component_length_px(frame_bgr, window, window_water_, raw, labels, i, local, rule);
      blobs.push_back(std::move(b));
    }
  }
  return blobs;
}

}  // namespace flotilla::video
