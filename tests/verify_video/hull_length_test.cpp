#include "verify/video/hull_length.h"

#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

namespace flotilla::video {
namespace {

/// Is the point (u forward, v across, pixels, about the shape's centre) inside the shape?
using Shape = std::function<bool(double u, double v)>;

/// An ellipse of half length `a`, half beam `b`.
Shape ellipse(double a, double b) {
  return [a, b](double u, double v) { return (u / a) * (u / a) + (v / b) * (v / b) <= 1.0; };
}
/// A kayak: two circular arcs meeting at both ends (a lens) of half length `a`, half beam `b`.
Shape kayak(double a, double b) {
  const double r = (a * a + b * b) / (2.0 * b);
  const double d = r - b;
  return [r, d](double u, double v) {
    return u * u + (v - d) * (v - d) <= r * r && u * u + (v + d) * (v + d) <= r * r;
  };
}
/// A box of half length `a`, half beam `b`.
Shape box(double a, double b) {
  return [a, b](double u, double v) { return std::abs(u) <= a && std::abs(v) <= b; };
}

/// The renderer's hull (boat_painter.cpp): a two-segment pointed bow and a square stern, half length `a`.
Shape bow_and_stern(double a, double b) {
  return [a, b](double u, double v) {
    const double pts[7][2] = {{a, 0.0},       {0.8 * a, 0.5 * b}, {0.45 * a, b},      {-a, 0.9 * b},
                              {-a, -0.9 * b}, {0.45 * a, -b},     {0.8 * a, -0.5 * b}};
    for (int i = 0; i < 7; ++i) {
      const double* p = pts[i];
      const double* q = pts[(i + 1) % 7];
      if ((q[0] - p[0]) * (v - p[1]) - (q[1] - p[1]) * (u - p[0]) < 0.0) return false;
    }
    return true;
  };
}

/// The exact cover (16x16 supersampled) of `shape` centred at (cx, cy), long axis at `angle_rad`, and the
/// pixels at least half covered as the region.
void paint(const Shape& shape, double cx, double cy, double angle_rad, cv::Mat& cover, cv::Mat& region) {
  cover = cv::Mat(64, 64, CV_32FC1, cv::Scalar(0));
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  constexpr int kSub = 16;
  for (int y = 0; y < cover.rows; ++y) {
    for (int x = 0; x < cover.cols; ++x) {
      int in = 0;
      for (int j = 0; j < kSub; ++j) {
        for (int i = 0; i < kSub; ++i) {
          const double dx = x + (i + 0.5) / kSub - 0.5 - cx;
          const double dy = y + (j + 0.5) / kSub - 0.5 - cy;
          in += shape(c * dx + s * dy, -s * dx + c * dy) ? 1 : 0;
        }
      }
      cover.at<float>(y, x) = static_cast<float>(in) / (kSub * kSub);
    }
  }
  region = cover >= 0.5f;
}

/// The errors of measure_hull_length_px() over `n` random poses of `shape`, `length_px` long, pixels.
struct Errors {
  double mean = 0.0;   ///< signed: the bias, which is what a scale averaged over many frames keeps
  double worst = 0.0;  ///< absolute
};
Errors errors(const Shape& shape, double length_px, int n, double noise = 0.0) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, noise);
  Errors e;
  for (int k = 0; k < n; ++k) {
    cv::Mat cover;
    cv::Mat region;
    paint(shape, 32.0 + unit(rng), 32.0 + unit(rng), 3.14159265358979 * unit(rng), cover, region);
    if (noise > 0.0) {
      for (auto it = cover.begin<float>(); it != cover.end<float>(); ++it)
        *it += static_cast<float>(gauss(rng));
    }
    const double error = measure_hull_length_px(cover, region) - length_px;
    e.mean += error / n;
    e.worst = std::max(e.worst, std::abs(error));
  }
  return e;
}

/// Expects a bias under 0.3 px and every pose within 0.8 px (a 1.1 m boat at 20 px/m is 22 px: 1.4 % and
/// 3.6 %).
void expect_accurate(const Shape& shape, double length_px, double noise = 0.0) {
  const Errors e = errors(shape, length_px, 40, noise);
  EXPECT_LT(std::abs(e.mean), 0.3) << length_px << " px";
  EXPECT_LT(e.worst, 0.8) << length_px << " px";
}

// Tests that a kayak (pointed at both ends) measures its length at 15-26 px/m (a 1.1 m boat).
TEST(HullLengthTest, PointedBothEnds) {
  for (double length : {16.5, 22.0, 28.6}) expect_accurate(kayak(0.5 * length, 0.15 * length), length);
}

// Tests that blunt ends (an ellipse, a box) are placed as well as pointed ones.
TEST(HullLengthTest, BluntEnds) {
  for (double length : {16.5, 22.0, 28.6}) {
    expect_accurate(ellipse(0.5 * length, 0.22 * length), length);
    expect_accurate(box(0.5 * length, 0.2 * length), length);
  }
}

// Tests that the renderer's hull (two-segment bow, square stern) measures its length.
TEST(HullLengthTest, BowAndStern) {
  for (double length : {16.5, 22.0, 28.6}) expect_accurate(bow_and_stern(0.5 * length, 0.2 * length), length);
}

// Tests that sensor noise on the cover (5 % of the hull's difference) leaves the length accurate.
TEST(HullLengthTest, NoisyCover) {
  expect_accurate(kayak(11.0, 3.3), 22.0, /* noise = */ 0.05);
}

// Tests that an empty region or mismatched inputs give 0.
TEST(HullLengthTest, BadInputGivesZero) {
  const cv::Mat cover(8, 8, CV_32FC1, cv::Scalar(0));
  EXPECT_EQ(measure_hull_length_px(cover, cv::Mat(8, 8, CV_8UC1, cv::Scalar(0))), 0.0);
  EXPECT_EQ(measure_hull_length_px(cover, cv::Mat(4, 4, CV_8UC1, cv::Scalar(255))), 0.0);
}

}  // namespace
}  // namespace flotilla::video
