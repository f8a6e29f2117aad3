#include "verify/video/hull_appearance.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace flotilla::video {
namespace {

constexpr double kCoreFraction = 0.7;  // of the distance transform at the label point
constexpr float kSameColour = 0.08f;   // relative units: colours closer than this are one
constexpr size_t kMaxColours = 16;
constexpr int kFirstHalfWindowPx = 24;
constexpr int kColoursPerBoat = 2;
constexpr double kOffCentre = 0.2;  // of the region's long side: farther, a colour is not centred on the boat
constexpr double kNearWhiteRad = 20.0 * 3.14159265358979 / 180.0;
const float kCosPlane2 = static_cast<float>(std::cos(kNearWhiteRad) * std::cos(kNearWhiteRad));

/// The region around `p` that differs from the water, as a mask over `window` (empty if none near `p`).
cv::Mat region_near(const cv::Mat& frame, const WaterModel& water, const PixelRule& rule, Point2 p,
                    cv::Rect& window) {
  const cv::Rect image(0, 0, frame.cols, frame.rows);
  for (int half = kFirstHalfWindowPx;; half *= 2) {
    window =
        cv::Rect(static_cast<int>(p.x) - half, static_cast<int>(p.y) - half, 2 * half + 1, 2 * half + 1) &
        image;
    if (window.empty()) return {};
    cv::Mat water_px;
    water.water_in(window, water_px);
    cv::Mat differs(window.size(), CV_8UC1, cv::Scalar(0));
    for (int y = 0; y < window.height; ++y) {
      const uint8_t* f = frame.ptr<uint8_t>(window.y + y) + 3 * window.x;
      const uint8_t* w = water_px.ptr<uint8_t>(y);
      uint8_t* d = differs.ptr<uint8_t>(y);
      for (int x = 0; x < window.width; ++x) d[x] = rule.differs(f + 3 * x, w + 3 * x) ? 255 : 0;
    }
    cv::morphologyEx(differs, differs, cv::MORPH_OPEN, cv::Mat());
    cv::Mat labels;
    cv::Mat stats;
    cv::Mat centroids;
    const int n = cv::connectedComponentsWithStats(differs, labels, stats, centroids, 8);
    // The component under the point, else the largest one within a quarter window of it.
    const cv::Point local(static_cast<int>(p.x) - window.x, static_cast<int>(p.y) - window.y);
    int chosen = local.inside(cv::Rect(0, 0, window.width, window.height)) ? labels.at<int>(local) : 0;
    if (chosen == 0) {
      int best_area = 0;
      for (int i = 1; i < n; ++i) {
        const double dx = centroids.at<double>(i, 0) - local.x;
        const double dy = centroids.at<double>(i, 1) - local.y;
        if (std::hypot(dx, dy) <= 0.5 * half && stats.at<int>(i, cv::CC_STAT_AREA) > best_area) {
          best_area = stats.at<int>(i, cv::CC_STAT_AREA);
          chosen = i;
        }
      }
    }
    if (chosen == 0) return {};
    const cv::Rect box(stats.at<int>(chosen, cv::CC_STAT_LEFT), stats.at<int>(chosen, cv::CC_STAT_TOP),
                       stats.at<int>(chosen, cv::CC_STAT_WIDTH), stats.at<int>(chosen, cv::CC_STAT_HEIGHT));
    const bool cut = box.x == 0 || box.y == 0 || box.br().x == window.width || box.br().y == window.height;
    const bool at_image_edge = window.width < 2 * half + 1 || window.height < 2 * half + 1;
    if (!cut || at_image_edge || 2 * half > std::max(frame.cols, frame.rows)) return labels == chosen;
  }
}

}  // namespace

PixelRule::PixelRule(const HullAppearance& appearance, cv::Vec3f spread, PixelRuleOptions options)
    : options_(options) {
  for (int c = 0; c < 3; ++c) inv_spread_[c] = 1.0f / std::max(1e-4f, spread[c]);
  for (const cv::Vec3f& r : appearance.colours) {
    const cv::Vec3f h = r.mul(inv_spread_);
    const float norm2 = h.dot(h);
    if (norm2 <= 0.0f) continue;
    const auto off = static_cast<float>(options_.max_off_line);
    lines_.push_back({r, h, norm2, off * off * norm2});
  }
  for (size_t i = 0; i < lines_.size(); ++i) {
    for (size_t j = i + 1; j < lines_.size(); ++j) {
      const Line& a = lines_[i];
      const Line& b = lines_[j];
      const float cross = a.h.dot(b.h);
      // Colours less than 20 degrees apart (a hull and its fainter cabin) make no plane: a mixture of them is
      // on the line, and the plane would take the fainter one's share, as a line test on every line would.
      if (cross > 0.0f && cross * cross > kCosPlane2 * a.norm2 * b.norm2) continue;
      const float det = a.norm2 * b.norm2 - cross * cross;
      pairs_.push_back({i, j, b.norm2 / det, -cross / det, a.norm2 / det, std::min(a.off2, b.off2)});
    }
  }
}

bool PixelRule::whitened(const uint8_t* bgr, const uint8_t* water_bgr, cv::Vec3f& z) const {
  int contrast = 0;
  for (int c = 0; c < 3; ++c) contrast = std::max(contrast, std::abs(int{bgr[c]} - int{water_bgr[c]}));
  if (contrast < options_.min_contrast) return false;
  z = relative_difference(bgr, water_bgr).mul(inv_spread_);
  return z.dot(z) >= options_.min_sigmas * options_.min_sigmas;
}

bool PixelRule::differs(const uint8_t* bgr, const uint8_t* water_bgr) const {
  cv::Vec3f z;
  return whitened(bgr, water_bgr, z);
}

float PixelRule::min_share(const cv::Vec3f& z, const uint8_t* water_bgr, double share_scale) const {
  static const float kCosNearWhite2 = static_cast<float>(std::cos(kNearWhiteRad) * std::cos(kNearWhiteRad));
  const uint8_t white[3] = {255, 255, 255};
  const cv::Vec3f to_white = relative_difference(white, water_bgr).mul(inv_spread_);
  const float along_white = z.dot(to_white);
  const bool near_white =
      along_white > 0.0f && along_white * along_white > kCosNearWhite2 * z.dot(z) * to_white.dot(to_white);
  return static_cast<float>(share_scale * (near_white ? options_.min_share_near_white : options_.min_share));
}

bool PixelRule::on_a_line(const cv::Vec3f& z, const uint8_t* water_bgr, double share_scale) const {
  const float z2 = z.dot(z);
  // The share is read on the hull line the pixel lies nearest (by angle): the test on every line would
  // favour the faintest colour (a cabin), on whose line a hull's edge pixel shows a larger share.
  const Line* nearest = nullptr;
  float nearest_sin2 = 2.0f;
  float nearest_along = 0.0f;
  for (const Line& l : lines_) {
    const float along = z.dot(l.h);  // = share * |h|^2
    if (along <= 0.0f) continue;
    const float sin2 = 1.0f - along * along / (l.norm2 * z2);
    if (sin2 < nearest_sin2) {
      nearest_sin2 = sin2;
      nearest = &l;
      nearest_along = along;
    }
  }
  if (nearest == nullptr || nearest_along < min_share(z, water_bgr, share_scale) * nearest->norm2)
    return false;
  // Squared distance from the line: |z|^2 sin^2.
  return z2 * nearest_sin2 <= nearest->off2;
}

bool PixelRule::on_a_plane(const cv::Vec3f& z, const uint8_t* water_bgr) const {
  const float z2 = z.dot(z);
  const float share = min_share(z, water_bgr, 1.0);
  for (const Pair& p : pairs_) {
    const float zi = z.dot(lines_[p.i].h);
    const float zj = z.dot(lines_[p.j].h);
    const float a = p.inv00 * zi + p.inv01 * zj;
    const float b = p.inv01 * zi + p.inv11 * zj;
    if (a < 0.0f || b < 0.0f || a + b < share) continue;
    // Least-squares residual: |z|^2 - (a z.h_i + b z.h_j).
    if (z2 - (a * zi + b * zj) <= p.off2) return true;
  }
  return false;
}

bool PixelRule::is_boat(const uint8_t* bgr, const uint8_t* water_bgr) const {
  cv::Vec3f z;
  if (!whitened(bgr, water_bgr, z)) return false;
  return on_a_line(z, water_bgr, 1.0) || on_a_plane(z, water_bgr);
}

int PixelRule::nearest_colour(const uint8_t* bgr, const uint8_t* water_bgr) const {
  const cv::Vec3f z = relative_difference(bgr, water_bgr).mul(inv_spread_);
  const float z2 = z.dot(z);
  int nearest = -1;
  float nearest_sin2 = 2.0f;
  for (size_t i = 0; i < lines_.size(); ++i) {
    const float along = z.dot(lines_[i].h);
    if (along <= 0.0f) continue;
    const float sin2 = 1.0f - along * along / (lines_[i].norm2 * z2);
    if (sin2 < nearest_sin2) {
      nearest_sin2 = sin2;
      nearest = static_cast<int>(i);
    }
  }
  return nearest;
}

float PixelRule::cover(const uint8_t* bgr, const uint8_t* water_bgr, int colour) const {
  if (colour < 0 || colour >= colour_count()) return 0.0f;
  const Line& l = lines_[static_cast<size_t>(colour)];
  // Off the hull's line (farther than the rule allows) a pixel is something else: foam, glint, shadow.
  const cv::Vec3f z = relative_difference(bgr, water_bgr).mul(inv_spread_);
  const float along = z.dot(l.h);
  if (z.dot(z) - along * along / l.norm2 > l.off2) return 0.0f;
  // BT.601 luma weights, BGR order.
  constexpr float kB = 0.114f;
  constexpr float kG = 0.587f;
  constexpr float kR = 0.299f;
  // The hull's difference from the water, in levels (relative_difference reads water below 8 as 8).
  const auto level = [water_bgr](int c) { return std::max(8.0f, static_cast<float>(water_bgr[c])); };
  const float hull_luma = kB * level(0) * l.r[0] + kG * level(1) * l.r[1] + kR * level(2) * l.r[2];
  if (std::abs(hull_luma) >= kLumaCoverLevels) {
    const auto diff = [bgr, water_bgr](int c) {
      return static_cast<float>(bgr[c]) - static_cast<float>(water_bgr[c]);
    };
    const float luma = kB * diff(0) + kG * diff(1) + kR * diff(2);
    return luma / hull_luma;
  }
  return along / l.norm2;
}

bool PixelRule::is_candidate(const uint8_t* bgr, const uint8_t* water_bgr, double share_scale) const {
  cv::Vec3f z;
  return whitened(bgr, water_bgr, z) && on_a_line(z, water_bgr, share_scale);
}

HullAppearance learn_hull_appearance(const cv::Mat& frame_bgr, const WaterModel& water,
                                     const std::vector<Point2>& points_px, const PixelRuleOptions& options,
                                     double& boat_length_px) {
  const PixelRule rule(HullAppearance{}, water.spread(), options);
  HullAppearance learned;
  std::vector<double> lengths;
  for (const Point2& p : points_px) {
    cv::Rect window;
    const cv::Mat region = region_near(frame_bgr, water, rule, p, window);
    if (region.empty() || cv::countNonZero(region) == 0) continue;
    std::vector<cv::Point> pixels;
    cv::findNonZero(region, pixels);
    const cv::RotatedRect rect = cv::minAreaRect(pixels);
    lengths.push_back(std::max(rect.size.width, rect.size.height) + 1.0);

    // The thick part around the point: distance transform of the region (padded, so the window's edge is
    // not taken for water).
    cv::Mat padded;
    cv::copyMakeBorder(region, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::Mat distance;
    cv::distanceTransform(padded, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    const cv::Point local(static_cast<int>(p.x) - window.x + 1, static_cast<int>(p.y) - window.y + 1);
    double at_point =
        local.inside(cv::Rect(0, 0, distance.cols, distance.rows)) ? distance.at<float>(local) : 0.0;
    if (at_point <= 0.0) cv::minMaxLoc(distance, nullptr, &at_point);
    cv::Mat water_px;
    water.water_in(window, water_px);
    std::vector<cv::Vec3f> core;
    std::vector<cv::Point2f> where;  // image positions of the core pixels
    for (int y = 0; y < window.height; ++y) {
      const float* d = distance.ptr<float>(y + 1) + 1;
      const uint8_t* f = frame_bgr.ptr<uint8_t>(window.y + y) + 3 * window.x;
      const uint8_t* w = water_px.ptr<uint8_t>(y);
      for (int x = 0; x < window.width; ++x) {
        if (d[x] < kCoreFraction * at_point) continue;
        core.push_back(relative_difference(f + 3 * x, w + 3 * x));
        where.emplace_back(static_cast<float>(window.x + x), static_cast<float>(window.y + y));
      }
    }
    if (core.empty()) continue;
    const cv::Mat samples(static_cast<int>(core.size()), 3, CV_32F, core.data());
    std::vector<cv::Vec3f> colours;
    if (samples.rows >= 24) {
      // Two colours (hull and cabin or marker, or hull and a glint lying on it); a colour is the boat's
      // only if it is more than a few stray pixels and centred on the label (a glint on the hull is not).
      cv::Mat assignment;
      cv::Mat centres;
      cv::kmeans(samples, kColoursPerBoat, assignment,
                 cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 1e-4), 3,
                 cv::KMEANS_PP_CENTERS, centres);
      for (int k = 0; k < kColoursPerBoat; ++k) {
        cv::Point2f mean(0.0f, 0.0f);
        int count = 0;
        for (int i = 0; i < samples.rows; ++i) {
          if (assignment.at<int>(i) != k) continue;
          mean += where[static_cast<size_t>(i)];
          ++count;
        }
        if (count * 8 < samples.rows) continue;
        mean *= 1.0f / static_cast<float>(count);
        if (std::hypot(mean.x - p.x, mean.y - p.y) > kOffCentre * lengths.back()) continue;
        colours.emplace_back(centres.at<float>(k, 0), centres.at<float>(k, 1), centres.at<float>(k, 2));
      }
    } else {
      const cv::Scalar mean = cv::mean(samples.reshape(3));
      colours.emplace_back(static_cast<float>(mean[0]), static_cast<float>(mean[1]),
                           static_cast<float>(mean[2]));
    }
    for (const cv::Vec3f& c : colours) {
      const bool known = std::any_of(learned.colours.begin(), learned.colours.end(),
                                     [&c](const cv::Vec3f& k) { return cv::norm(c - k) < kSameColour; });
      if (!known && learned.colours.size() < kMaxColours) learned.colours.push_back(c);
    }
  }
  boat_length_px = 0.0;
  if (!lengths.empty()) {
    std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2),
                     lengths.end());
    boat_length_px = lengths[lengths.size() / 2];
  }
  return learned;
}

}  // namespace flotilla::video
