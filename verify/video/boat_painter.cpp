#include "verify/video/boat_painter.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace flotilla::video {
namespace {

constexpr int kShift = 4;  // fractional bits for sub-pixel drawing

cv::Point fixed_point(double x, double y) {
  return {cvRound(x * (1 << kShift)), cvRound(y * (1 << kShift))};
}

}  // namespace

HullPaint HullPaint::of(cv::Scalar hull_bgr) {
  const double brightest = std::max({hull_bgr[0], hull_bgr[1], hull_bgr[2]});
  const double shift = brightest < 128.0 ? 30.0 : -30.0;
  const auto channel = [&](int c) { return std::clamp(hull_bgr[c] + shift, 0.0, 255.0); };
  return {hull_bgr, cv::Scalar(channel(0), channel(1), channel(2))};
}

namespace {

/// The hull's outline in boat coordinates (forward, starboard), convex, in drawing order, and its area
/// centroid (the pose is the centroid: what an overhead camera measures).
struct HullShape {
  std::array<Point2, 7> outline;
  Point2 centroid;
  double half_l;
  double half_b;
};

HullShape hull_shape(double length_px, double beam_px) {
  HullShape h;
  // OpenCV's anti-aliased fill paints about half a pixel beyond the outline; drawing the outline half a pixel
  // inside keeps the hull, as a thresholded image sees it, at its nominal size.
  h.half_l = std::max(0.5, 0.5 * length_px - 0.5);
  h.half_b = std::max(0.5, 0.5 * beam_px - 0.5);
  const double l = h.half_l;
  const double b = h.half_b;
  h.outline = {{{l, 0.0},
                {0.8 * l, 0.5 * b},
                {0.45 * l, b},
                {-l, 0.9 * b},
                {-l, -0.9 * b},
                {0.45 * l, -b},
                {0.8 * l, -0.5 * b}}};
  double area2 = 0.0;
  Point2 c;
  for (size_t i = 0; i < h.outline.size(); ++i) {
    const Point2 p = h.outline[i];
    const Point2 q = h.outline[(i + 1) % h.outline.size()];
    const double cross = p.x * q.y - q.x * p.y;
    area2 += cross;
    c.x += (p.x + q.x) * cross;
    c.y += (p.y + q.y) * cross;
  }
  h.centroid = {c.x / (3.0 * area2), c.y / (3.0 * area2)};
  return h;
}

/// `points` (boat coordinates, relative to the hull's centroid when `about_centroid`) placed in the image.
template <size_t N>
std::array<cv::Point, N> place(const std::array<Point2, N>& points, const HullShape& h, Point2 center_px,
                               double angle_rad, bool about_centroid) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  std::array<cv::Point, N> out;
  for (size_t i = 0; i < N; ++i) {
    const Point2 p =
        about_centroid ? Point2{points[i].x - h.centroid.x, points[i].y - h.centroid.y} : points[i];
    out[i] = fixed_point(center_px.x + c * p.x - s * p.y, center_px.y + s * p.x + c * p.y);
  }
  return out;
}

}  // namespace

void draw_hull(cv::Mat& frame_bgr, Point2 center_px, double angle_rad, double length_px, double beam_px,
               std::optional<cv::Scalar> marker_bgr, const HullPaint& paint) {
  const HullShape h = hull_shape(length_px, beam_px);
  const auto pts = place(h.outline, h, center_px, angle_rad, true);
  cv::fillConvexPoly(frame_bgr, pts.data(), static_cast<int>(pts.size()), paint.hull, cv::LINE_AA, kShift);
  if (marker_bgr) {
    // Deck marker, centred on the area centroid (the outline's origin shifted by -centroid).
    const std::array<Point2, 4> patch = {{{0.6 * h.half_l, 0.7 * h.half_b},
                                          {-0.6 * h.half_l, 0.7 * h.half_b},
                                          {-0.6 * h.half_l, -0.7 * h.half_b},
                                          {0.6 * h.half_l, -0.7 * h.half_b}}};
    const auto deck = place(patch, h, center_px, angle_rad, false);
    cv::fillConvexPoly(frame_bgr, deck.data(), 4, *marker_bgr, cv::LINE_AA, kShift);
    return;
  }
  // Cabin: a small rectangle of the cabin colour.
  const std::array<Point2, 4> box = {{{0.2 * h.half_l, 0.5 * h.half_b},
                                      {-0.4 * h.half_l, 0.5 * h.half_b},
                                      {-0.4 * h.half_l, -0.5 * h.half_b},
                                      {0.2 * h.half_l, -0.5 * h.half_b}}};
  const auto cabin = place(box, h, center_px, angle_rad, true);
  cv::fillConvexPoly(frame_bgr, cabin.data(), 4, paint.cabin, cv::LINE_AA, kShift);
}

void draw_shadow(cv::Mat& frame_bgr, Point2 center_px, double angle_rad, double length_px, double beam_px,
                 Point2 offset_px, double depth) {
  const HullShape h = hull_shape(length_px, beam_px);
  const Point2 at{center_px.x + offset_px.x, center_px.y + offset_px.y};
  const int reach = static_cast<int>(std::ceil(0.5 * length_px)) + 2;
  const cv::Rect box =
      cv::Rect(static_cast<int>(at.x) - reach, static_cast<int>(at.y) - reach, 2 * reach + 1, 2 * reach + 1) &
      cv::Rect(0, 0, frame_bgr.cols, frame_bgr.rows);
  if (box.empty()) return;
  auto pts = place(h.outline, h, {at.x - box.x, at.y - box.y}, angle_rad, true);
  cv::Mat coverage(box.size(), CV_8UC1, cv::Scalar(0));
  cv::fillConvexPoly(coverage, pts.data(), static_cast<int>(pts.size()), cv::Scalar(255), cv::LINE_AA,
                     kShift);
  cv::Mat gain;
  coverage.convertTo(gain, CV_32F, -depth / 255.0, 1.0);
  cv::Mat roi = frame_bgr(box);
  cv::Mat roi_f;
  roi.convertTo(roi_f, CV_32FC3);
  cv::Mat gain3;
  cv::cvtColor(gain, gain3, cv::COLOR_GRAY2BGR);
  cv::multiply(roi_f, gain3, roi_f);
  roi_f.convertTo(roi, CV_8UC3);
}

void draw_wake(cv::Mat& frame_bgr, std::span<const Point2> trail_px, double beam_px,
               const cv::Scalar& water_bgr) {
  if (trail_px.size() < 2) return;
  const cv::Scalar foam(225, 220, 210);
  const double n = static_cast<double>(trail_px.size() - 1);
  // Oldest first so that fresh foam is drawn on top.
  for (size_t i = trail_px.size() - 1; i >= 1; --i) {
    const double age = static_cast<double>(i) / n;  // 0 fresh .. 1 old
    const double fade = 0.65 * (1.0 - age);
    const cv::Scalar colour = foam * fade + water_bgr * (1.0 - fade);
    const int thickness = std::max(1, static_cast<int>(std::lround(beam_px * (0.5 + 1.5 * age))));
    cv::line(frame_bgr, fixed_point(trail_px[i].x, trail_px[i].y),
             fixed_point(trail_px[i - 1].x, trail_px[i - 1].y), colour, thickness, cv::LINE_AA, kShift);
  }
}

}  // namespace flotilla::video
