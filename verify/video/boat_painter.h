// Draws boats, their shadows and their wakes for the synthetic overhead video.
#pragma once

#include <optional>
#include <span>

#include <opencv2/core.hpp>

#include "verify/video/geometry.h"

namespace flotilla::video {

/// Hull and cabin colours, BGR. The default is the dark hull of the first renders.
struct HullPaint {
  cv::Scalar hull = cv::Scalar(48, 44, 40);
  cv::Scalar cabin = cv::Scalar(78, 74, 70);

  /// A hull of `hull_bgr` with a cabin 30 levels lighter (hulls darker than mid-grey) or darker (lighter
  /// ones).
  static HullPaint of(cv::Scalar hull_bgr);
};

/// Draws an oriented hull (pointed bow, square stern, a cabin) of `length_px` x `beam_px` centred at
/// `center_px`, bow pointing along image angle `angle_rad` (atan2 of pixel dy, dx); anti-aliased.
/// With `marker_bgr` the cabin is replaced by a deck patch of that colour (0.6 of the length, 0.7 of the
/// beam) centred on the hull's area centroid, so that the marker's centroid is the boat's position.
void draw_hull(cv::Mat& frame_bgr, Point2 center_px, double angle_rad, double length_px, double beam_px,
               std::optional<cv::Scalar> marker_bgr = std::nullopt, const HullPaint& paint = {});

/// Darkens the water under a hull-shaped shadow cast `offset_px` away from the hull (drawn before it):
/// brightness times (1 - `depth`).
void draw_shadow(cv::Mat& frame_bgr, Point2 center_px, double angle_rad, double length_px, double beam_px,
                 Point2 offset_px, double depth);

/// Draws a foam wake along `trail_px` (the stern's past positions, newest first) over water of colour
/// `water_bgr`: a widening, fading band lighter than the water. Nothing is drawn for fewer than two points.
void draw_wake(cv::Mat& frame_bgr, std::span<const Point2> trail_px, double beam_px,
               const cv::Scalar& water_bgr);

}  // namespace flotilla::video
