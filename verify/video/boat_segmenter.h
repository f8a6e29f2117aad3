// Finds boats in an overhead frame, whatever their colour against the water's.
//
// Per frame: (1) the water is modelled from the frame itself (water_model.h: local median colour and robust
// spread). (2) On the subsampled frame, pixels that the hull rule (hull_appearance.h) accepts at a loose
// share mark candidate regions, dilated and merged into full-resolution windows. (3) In each window every
// pixel is classified by the hull rule against the local water colour; the mask is opened and closed (3x3),
// its holes are filled (decks, cabins and markers of other colours inside a hull), and it is split into
// 8-connected components; each component's length is measured sub-pixel (hull_length.h) on the component
// regrown 2 px into the pixels the rule took (the opening takes 1-2 px off a pointed tip), from the cover of
// the blob's own hull colour (the one most of its outline's pixels lie nearest). (4) Blob rule, documented in
// docs/VIDEO.md: keep a component if area >= min_area_px, its fill of the minimum-area rectangle >= min_fill,
// its aspect (long/short) <= max_aspect, and, once the expected single-boat area A is known, A*min_area_ratio
// <= area <= A*max_area_ratio (touching boats merge into one blob of about k*A). What passes and is no boat
// (glint on white hulls, a buoy) is left to the tracker's gate (persistence).
//
// The hull colours are learned from the labelled boats (learn()); until then hulls are taken to be darker
// than the water.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "verify/video/geometry.h"
#include "verify/video/hull_appearance.h"
#include "verify/video/water_model.h"

namespace flotilla::video {

/// One connected boat region that passed the blob rule.
struct Blob {
  Point2 centroid_px;         ///< sub-pixel, from the region's image moments
  double area_px = 0.0;       ///< pixel count
  double long_axis_px = 0.0;  ///< minimum-area rectangle, long side (pixel extents, i.e. +1)
  double short_axis_px = 0.0;
  double length_px = 0.0;  ///< the hull's length, sub-pixel from its cover (hull_length.h); 0 if unmeasured
  double angle_deg = 0.0;  ///< the rectangle's angle, cv::RotatedRect convention
  cv::Rect bbox_px;        ///< bounding box in the frame
  bool touches_border = false;  ///< cut by the image edge: size and centroid are partial
  cv::Mat mask;                 ///< CV_8UC1, bbox-sized, 255 on the region's pixels
};

/// Thresholds of the blob rule (the pixel rule's are in `pixels`).
struct SegmenterOptions {
  PixelRuleOptions pixels;
  double candidate_share_scale = 0.5;  ///< the subsampled frame's looser rule (min_share x this)
  double min_area_px = 12.0;           ///< smaller regions are speckle
  double min_fill = 0.4;               ///< area / minimum-area-rectangle area
  double max_aspect = 6.0;             ///< long / short axis
  double min_area_ratio = 0.35;        ///< of the expected boat area, once known
  double max_area_ratio = 4.5;         ///< likewise (up to four boats touching)
};

/// Segments frames one at a time; holds the learned hull colours and scratch buffers between calls.
class BoatSegmenter {
 public:
  explicit BoatSegmenter(SegmenterOptions options = {})
      : options_(options), appearance_(HullAppearance::dark_default()) {}

  /// Learns the hull colours from the boats at `points_px` on `frame_bgr` (the labels), and adds
  /// `known_bgr`, colours known to be on hulls (deck markers). Returns false, and keeps what it had, if no
  /// point has a region that differs from the water.
  [[nodiscard]] bool learn(const cv::Mat& frame_bgr, const std::vector<Point2>& points_px,
                           const std::vector<cv::Vec3b>& known_bgr = {});
  [[nodiscard]] const HullAppearance& appearance() const { return appearance_; }

  /// Sets the expected area of one boat in pixels (0 = unknown: no area ratio test).
  void set_expected_boat_area_px(double area_px) { expected_area_px_ = area_px; }
  [[nodiscard]] double expected_boat_area_px() const { return expected_area_px_; }

  /// The blobs in `frame_bgr` (CV_8UC3, any size); empty for an empty frame or open water.
  [[nodiscard]] std::vector<Blob> segment(const cv::Mat& frame_bgr);

  /// The water model of the last frame.
  [[nodiscard]] const WaterModel& water() const { return water_; }

 private:
  SegmenterOptions options_;
  HullAppearance appearance_;
  double expected_area_px_ = 0.0;
  double boat_length_px_ = 0.0;  ///< from learn(), sizes the water model's window
  WaterModel water_;
  cv::Mat difference_;
  cv::Mat contrast_;
  cv::Mat candidates_;
  cv::Mat window_water_;
};

}  // namespace flotilla::video
