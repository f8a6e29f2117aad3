#include "verify/video/hull_length.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace flotilla::video {
namespace {

constexpr float kHalf = 0.5f;
constexpr float kBand = 0.3f;    // cover of a band (a wake) that goes on beyond a hull's edge
constexpr int kBandPx = 3;       // ... for this many pixels
constexpr float kSolid = 0.75f;  // an edge pixel covered less than this may be a band's
constexpr int kPeelPx = 3;       // a band is peeled off the region at most this deep
constexpr int kDx[4] = {1, -1, 0, 0};
constexpr int kDy[4] = {0, 0, 1, -1};

float clamped_at(const cv::Mat& cover, int x, int y) {
  if (x < 0 || y < 0 || x >= cover.cols || y >= cover.rows) return 0.0f;
  return std::clamp(cover.at<float>(y, x), 0.0f, 1.0f);
}

/// True if, from pixel (x, y) at the edge of `region`, something covered goes on for kBandPx pixels outside
/// the region in a direction leaving it: a wake or a glint touching the hull, not the hull's own edge (which
/// falls to water within a pixel or two, a pointed tip included).
bool leads_into_band(const cv::Mat& cover, const cv::Mat& region, int x, int y) {
  for (int k = 0; k < 4; ++k) {
    const int bx = x - kDx[k];
    const int by = y - kDy[k];
    if (bx < 0 || by < 0 || bx >= region.cols || by >= region.rows || region.at<uint8_t>(by, bx) == 0)
      continue;
    bool band = true;
    for (int step = 1; step <= kBandPx && band; ++step) {
      const int qx = x + step * kDx[k];
      const int qy = y + step * kDy[k];
      const bool in_region =
          qx >= 0 && qy >= 0 && qx < region.cols && qy < region.rows && region.at<uint8_t>(qy, qx) != 0;
      band = !in_region && clamped_at(cover, qx, qy) >= kBand;
    }
    if (band) return true;
  }
  return false;
}

/// A pixel's cover, and where its centre projects on the axis.
struct Mass {
  double s;
  double cover;
};

/// The fraction of a unit pixel's area (uniform) whose projection on the axis lies below `x` (relative to
/// its centre's): the projection is the sum of two uniform spreads, `a` = |cos| and `b` = |sin| wide.
double projected_cdf(double x, double a, double b) {
  if (a < b) std::swap(a, b);
  const double outer = 0.5 * (a + b);
  const double inner = 0.5 * (a - b);
  if (x <= -outer) return 0.0;
  if (x >= outer) return 1.0;
  if (b < 1e-6) return (x + 0.5 * a) / a;
  if (x < -inner) return (x + outer) * (x + outer) / (2.0 * a * b);
  if (x <= inner) return b / (2.0 * a) + (x + inner) / a;
  return 1.0 - (outer - x) * (outer - x) / (2.0 * a * b);
}

/// The hull's area beyond `cut` along the axis (all of `masses` measured outwards).
double area_beyond(const std::vector<Mass>& masses, double cut, double a, double b) {
  double area = 0.0;
  for (const Mass& m : masses) {
    if (m.s < cut - 1.0) continue;
    area += m.cover * (1.0 - projected_cdf(cut - m.s, a, b));
  }
  return area;
}

/// Where the end beyond `cut` (measured outwards) is: the hull's area A beyond the cut, its width W and how
/// fast that narrows outwards k, at the cut, make the end a power law w(d) = W (1 - d/e)^p, which holds a
/// tip (p = 1), a round end (p = 1/2) and a square one (p = 0) alike: e = A W / (W^2 - k A). Returns the
/// distance of the end beyond the cut (0 if the cut has no width).
double end_beyond(const std::vector<Mass>& masses, double cut, double a, double b, double step) {
  const auto width = [&](double at) {
    return (area_beyond(masses, at - 0.5 * step, a, b) - area_beyond(masses, at + 0.5 * step, a, b)) / step;
  };
  const double area = area_beyond(masses, cut, a, b);
  const double w = width(cut);
  if (w <= 0.5) return 0.0;
  const double narrowing = std::max(0.0, (width(cut - step) - width(cut + step)) / (2.0 * step));
  const double denominator = w * w - narrowing * area;
  // A denominator near 0 is an end that narrows faster than a tip: take it as a tip.
  return denominator > 0.5 * w * w ? area * w / denominator : 2.0 * area / w;
}

}  // namespace

double measure_hull_length_px(const cv::Mat& cover, const cv::Mat& core, const HullLengthOptions& options,
                              const cv::Mat& grow_into) {
  if (cover.type() != CV_32FC1 || core.type() != CV_8UC1 || cover.size() != core.size()) return 0.0;
  if (!grow_into.empty() && (grow_into.type() != CV_8UC1 || grow_into.size() != core.size())) return 0.0;
  // The region: the core regrown into `grow_into`, but not into a band leading away from it.
  cv::Mat region = core.clone();
  cv::Mat grown;
  for (int i = 0; i < (grow_into.empty() ? 0 : options.regrow_px); ++i) {
    cv::dilate(region, grown, cv::Mat());
    cv::Mat next = region.clone();
    for (int y = 0; y < region.rows; ++y) {
      for (int x = 0; x < region.cols; ++x) {
        if (region.at<uint8_t>(y, x) != 0 || grown.at<uint8_t>(y, x) == 0 || grow_into.at<uint8_t>(y, x) == 0)
          continue;
        if (!leads_into_band(cover, region, x, y)) next.at<uint8_t>(y, x) = 255;
      }
    }
    region = next;
  }
  // Peel off a translucent band the region took in (a fresh wake, as bright as a white hull's edge pixels):
  // edge pixels less than kSolid covered that lead into a band; the band then counts as water.
  cv::Mat band(region.size(), CV_8UC1, cv::Scalar(0));
  for (int i = 0; i < kPeelPx; ++i) {
    cv::Mat next = region.clone();
    bool peeled = false;
    for (int y = 0; y < region.rows; ++y) {
      for (int x = 0; x < region.cols; ++x) {
        if (region.at<uint8_t>(y, x) == 0 || clamped_at(cover, x, y) >= kSolid) continue;
        if (leads_into_band(cover, region, x, y)) {
          next.at<uint8_t>(y, x) = 0;
          band.at<uint8_t>(y, x) = 255;
          peeled = true;
        }
      }
    }
    region = next;
    if (!peeled) break;
  }
  const cv::Moments m = cv::moments(region, /* binaryImage = */ true);
  if (m.m00 < 3.0) return 0.0;
  const double cx = m.m10 / m.m00;
  const double cy = m.m01 / m.m00;
  const double theta = 0.5 * std::atan2(2.0 * m.mu11, m.mu20 - m.mu02);
  const double ux = std::cos(theta);
  const double uy = std::sin(theta);

  // Inside pixels count as covered; the outline is sought on the region and one pixel round it.
  cv::Mat inside;
  cv::erode(region, inside, cv::Mat(), cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat zone;
  cv::dilate(region, zone, cv::Mat());
  cv::Mat c(cover.size(), CV_32FC1);
  for (int y = 0; y < c.rows; ++y) {
    const float* in = cover.ptr<float>(y);
    const uint8_t* i = inside.ptr<uint8_t>(y);
    float* out = c.ptr<float>(y);
    for (int x = 0; x < c.cols; ++x) {
      const float own = std::clamp(in[x], 0.0f, 1.0f);
      out[x] = i[x] != 0 && own < kHalf ? 1.0f : own;
    }
  }
  c.setTo(0.0f, band);
  // Round the region, a pixel that leads into a band is the band's, not the hull's edge.
  for (int y = 0; y < c.rows; ++y) {
    for (int x = 0; x < c.cols; ++x) {
      if (zone.at<uint8_t>(y, x) != 0 && region.at<uint8_t>(y, x) == 0 &&
          leads_into_band(cover, region, x, y))
        c.at<float>(y, x) = 0.0f;
    }
  }
  std::vector<double> outline;  // the outline's points, along the axis
  const auto add = [&](double x, double y) { outline.push_back((x - cx) * ux + (y - cy) * uy); };
  const int* dxs = kDx;
  const int* dys = kDy;
  for (int y = 0; y < c.rows; ++y) {
    const uint8_t* z = zone.ptr<uint8_t>(y);
    const float* row = c.ptr<float>(y);
    for (int x = 0; x < c.cols; ++x) {
      const float cp = row[x];
      if (z[x] == 0 || cp < kHalf) continue;
      for (int k = 0; k < 4; ++k) {
        const int qx = x + dxs[k];
        const int qy = y + dys[k];
        const float cq = (qx < 0 || qy < 0 || qx >= c.cols || qy >= c.rows) ? 0.0f : c.at<float>(qy, qx);
        if (cq >= kHalf) continue;
        const double f = (cp - kHalf) / std::max(1e-6f, cp - cq);
        add(x + f * dxs[k], y + f * dys[k]);
      }
    }
  }
  if (outline.size() < 4) return 0.0;
  const auto [lowest, highest] = std::minmax_element(outline.begin(), outline.end());
  const double s_min = *lowest;
  const double s_max = *highest;
  // The masses of the pixels near the outline (inside pixels are whole), and each end placed from them
  // at a cut `options.cut_in_px` in from the outline's extreme.
  std::vector<Mass> masses;
  for (int y = 0; y < c.rows; ++y) {
    const uint8_t* z = zone.ptr<uint8_t>(y);
    const float* row = c.ptr<float>(y);
    for (int x = 0; x < c.cols; ++x) {
      if (z[x] == 0 || row[x] <= 0.0f) continue;
      const double dx = x - cx;
      const double dy = y - cy;
      masses.push_back({dx * ux + dy * uy, row[x]});
    }
  }
  const double a = std::abs(ux);
  const double b = std::abs(uy);
  const double cut = options.cut_in_px;
  const double front = s_max - cut + end_beyond(masses, s_max - cut, a, b, options.width_step_px);
  for (Mass& p : masses) p.s = -p.s;  // the other end, measured outwards too
  const double back = -s_min - cut + end_beyond(masses, -s_min - cut, a, b, options.width_step_px);
  return front + back;
}

}  // namespace flotilla::video
