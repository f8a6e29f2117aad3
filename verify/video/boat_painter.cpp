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
  // The outline at its nominal size: the hull is painted with its exact cover (convex_cover), so it is as
  // long and as wide as it says. (OpenCV's anti-aliased fill paints about 0.7 px beyond an outline: a
  // 20 x 10 px rectangle holds 244 px of paint; the outline used to be drawn half a pixel inside for it.)
  h.half_l = std::max(0.5, 0.5 * length_px);
  h.half_b = std::max(0.5, 0.5 * beam_px);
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

/// `points` (boat coordinates, relative to the hull's centroid when `about_centroid`) placed in the image,
/// in pixels.
template <size_t N>
std::array<Point2, N> place_exact(const std::array<Point2, N>& points, const HullShape& h, Point2 center_px,
                                  double angle_rad, bool about_centroid = true) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  std::array<Point2, N> out;
  for (size_t i = 0; i < N; ++i) {
    const Point2 p =
        about_centroid ? Point2{points[i].x - h.centroid.x, points[i].y - h.centroid.y} : points[i];
    out[i] = {center_px.x + c * p.x - s * p.y, center_px.y + s * p.x + c * p.y};
  }
  return out;
}

constexpr int kCoverSamples = 8;  // per pixel side: the cover is exact to 1/64

/// The fraction of each pixel of `box` (pixel centres at integer coordinates) that the convex polygon
/// `poly` covers, CV_32FC1, from 8 x 8 samples per pixel.
template <size_t N>
cv::Mat convex_cover(const std::array<Point2, N>& poly, const cv::Rect& box) {
  // Orientation, so that inside is on the same side of every edge.
  double area2 = 0.0;
  for (size_t i = 0; i < N; ++i) {
    const Point2 p = poly[i];
    const Point2 q = poly[(i + 1) % N];
    area2 += p.x * q.y - q.x * p.y;
  }
  const double sign = area2 >= 0.0 ? 1.0 : -1.0;
  cv::Mat cover(box.size(), CV_32FC1, cv::Scalar(0));
  constexpr double kStep = 1.0 / kCoverSamples;
  for (int y = 0; y < box.height; ++y) {
    float* row = cover.ptr<float>(y);
    for (int x = 0; x < box.width; ++x) {
      int in = 0;
      for (int j = 0; j < kCoverSamples; ++j) {
        const double sy = box.y + y - 0.5 + (j + 0.5) * kStep;
        for (int i = 0; i < kCoverSamples; ++i) {
          const double sx = box.x + x - 0.5 + (i + 0.5) * kStep;
          bool inside = true;
          for (size_t k = 0; k < N && inside; ++k) {
            const Point2 p = poly[k];
            const Point2 q = poly[(k + 1) % N];
            inside = sign * ((q.x - p.x) * (sy - p.y) - (q.y - p.y) * (sx - p.x)) >= 0.0;
          }
          in += inside ? 1 : 0;
        }
      }
      row[x] = static_cast<float>(in) / (kCoverSamples * kCoverSamples);
    }
  }
  return cover;
}

/// The pixels of `frame` that `poly` may touch (its bounding box, one pixel out), clipped to the frame.
template <size_t N>
cv::Rect cover_box(const std::array<Point2, N>& poly, const cv::Mat& frame) {
  double x0 = poly[0].x;
  double x1 = x0;
  double y0 = poly[0].y;
  double y1 = y0;
  for (const Point2& p : poly) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  const int left = static_cast<int>(std::floor(x0)) - 1;
  const int top = static_cast<int>(std::floor(y0)) - 1;
  return cv::Rect(left, top, static_cast<int>(std::ceil(x1)) + 2 - left,
                  static_cast<int>(std::ceil(y1)) + 2 - top) &
         cv::Rect(0, 0, frame.cols, frame.rows);
}

/// Paints the convex polygon `poly` (image coordinates) in `colour` with its exact cover.
template <size_t N>
void paint_convex(cv::Mat& frame_bgr, const std::array<Point2, N>& poly, const cv::Scalar& colour) {
  const cv::Rect area = cover_box(poly, frame_bgr);
  if (area.empty()) return;
  const cv::Mat cover = convex_cover(poly, area);
  for (int y = 0; y < area.height; ++y) {
    const float* c = cover.ptr<float>(y);
    uint8_t* f = frame_bgr.ptr<uint8_t>(area.y + y) + 3 * area.x;
    for (int x = 0; x < area.width; ++x) {
      if (c[x] <= 0.0f) continue;
      for (int ch = 0; ch < 3; ++ch) {
        f[3 * x + ch] = cv::saturate_cast<uint8_t>(f[3 * x + ch] * (1.0 - c[x]) + colour[ch] * c[x]);
      }
    }
  }
}

}  // namespace

void draw_hull(cv::Mat& frame_bgr, Point2 center_px, double angle_rad, double length_px, double beam_px,
               std::optional<cv::Scalar> marker_bgr, const HullPaint& paint) {
  const HullShape h = hull_shape(length_px, beam_px);
  paint_convex(frame_bgr, place_exact(h.outline, h, center_px, angle_rad), paint.hull);
  if (marker_bgr) {
    // Deck marker, centred on the area centroid (the outline's origin shifted by -centroid).
    const std::array<Point2, 4> patch = {{{0.6 * h.half_l, 0.7 * h.half_b},
                                          {-0.6 * h.half_l, 0.7 * h.half_b},
                                          {-0.6 * h.half_l, -0.7 * h.half_b},
                                          {0.6 * h.half_l, -0.7 * h.half_b}}};
    paint_convex(frame_bgr, place_exact(patch, h, center_px, angle_rad, false), *marker_bgr);
    return;
  }
  // Cabin: a small rectangle of the cabin colour.
  const std::array<Point2, 4> box = {{{0.2 * h.half_l, 0.5 * h.half_b},
                                      {-0.4 * h.half_l, 0.5 * h.half_b},
                                      {-0.4 * h.half_l, -0.5 * h.half_b},
                                      {0.2 * h.half_l, -0.5 * h.half_b}}};
  paint_convex(frame_bgr, place_exact(box, h, center_px, angle_rad), paint.cabin);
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
  const cv::Mat coverage = convex_cover(place_exact(h.outline, h, at, angle_rad), box);
  cv::Mat gain;
  coverage.convertTo(gain, CV_32F, -depth, 1.0);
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
