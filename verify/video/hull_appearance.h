// What makes a pixel part of a boat, without assuming that hulls are darker, lighter or of any hue: the
// colours of the labelled boats, learned from the labels frame as offsets from the local water colour.
//
// A colour is kept as its relative difference from the water, r = pixel / water - 1 per channel, which a
// lens's vignetting or a cloud's shadow (both multiply water and hull alike) leave unchanged, and in which a
// pixel that a hull covers by a fraction a is a * r_hull (mixing is linear). Whitened by the water's spread
// (WaterModel::spread), a pixel z is a boat pixel if:
//   - it differs from the water: |z| >= min_sigmas and some channel differs by >= min_contrast levels;
//   - it lies on the way from the water to one of the hull colours h: its share a = z.h / |h|^2 is at least
//     min_share, and its distance from the line a*h at most max_off_line * |h|.
// The share is read on the hull line nearest the pixel by angle (on every line, the faintest colour, a
// cabin, would take in a hull's edge pixels). It must be min_share = 0.5, the half-covered pixel, so that
// blur, chroma subsampling and anti-aliasing do not bias a blob's size; but min_share_near_white for pixels
// within 20 degrees of the line from the water to white: foam and glint are white too, and a white hull can
// be told from the translucent foam of its own wake only by how much of it there is (a fresh wake is about
// 0.55 of a white hull's difference). What is not on the nearest hull's line is left out: glint and foam
// against dark and coloured hulls, shadows against light and coloured ones. Glint on white hulls is on the
// line; the tracker's gate (persistence) deals with it. At full resolution a pixel may also be a mixture of
// two hull colours and the water (z = a h1 + b h2, a, b >= 0, a + b >= the share, close to that plane): the
// blurred rim between a deck marker and its hull.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "verify/video/geometry.h"
#include "verify/video/water_model.h"

namespace flotilla::video {

/// The hull colours, as relative differences from the water (see the file comment).
struct HullAppearance {
  std::vector<cv::Vec3f> colours;

  /// Before anything is learned: a hull darker than the water in every channel.
  static HullAppearance dark_default() { return {{cv::Vec3f(-0.6f, -0.6f, -0.6f)}}; }
};

/// Thresholds of the pixel rule.
struct PixelRuleOptions {
  double min_contrast = 25.0;         ///< levels, in the channel that differs most
  double min_sigmas = 4.0;            ///< |z| in units of the water's spread
  double min_share = 0.5;             ///< of a hull colour
  double min_share_near_white = 0.6;  ///< of a hull colour, for pixels near the water-to-white line
  double max_off_line = 0.5;          ///< distance from the hull line, in units of |h|
};

/// The pixel rule for one frame: hull colours whitened by that frame's water spread.
class PixelRule {
 public:
  PixelRule(const HullAppearance& appearance, cv::Vec3f spread, PixelRuleOptions options);

  /// True if the pixel `bgr` over water `water_bgr` is part of a boat. The candidate rule (for the
  /// subsampled frame) is looser, `share_scale` times the share, and skips mixtures of two colours.
  [[nodiscard]] bool is_boat(const uint8_t* bgr, const uint8_t* water_bgr) const;
  [[nodiscard]] bool is_candidate(const uint8_t* bgr, const uint8_t* water_bgr, double share_scale) const;
  /// True if the pixel differs from the water at all, in any direction.
  [[nodiscard]] bool differs(const uint8_t* bgr, const uint8_t* water_bgr) const;

  /// The number of hull colours (lines) the rule holds.
  [[nodiscard]] int colour_count() const { return static_cast<int>(lines_.size()); }
  /// The index (0..colour_count()-1) of the hull colour whose line the pixel lies nearest by angle, or -1 if
  /// it lies on no hull colour's side of the water.
  [[nodiscard]] int nearest_colour(const uint8_t* bgr, const uint8_t* water_bgr) const;
  /// The fraction of the pixel that a hull of colour `colour` (an index as nearest_colour() gives) covers,
  /// unclamped: read from luma where that hull's luma differs from the water's by at least
  /// `kLumaCoverLevels` (4:2:0 video and JPEG carry colour at half resolution, so at a hull's edge colour
  /// reads up to a pixel of extra hull), else from colour (the share z.h / |h|^2). 0 for a bad index and
  /// for a pixel farther from the hull's line than the rule allows (foam, glint, shadow).
  [[nodiscard]] float cover(const uint8_t* bgr, const uint8_t* water_bgr, int colour) const;
  static constexpr float kLumaCoverLevels = 20.0f;

 private:
  struct Line {
    cv::Vec3f r;  ///< the colour, relative to the water (not whitened)
    cv::Vec3f h;
    float norm2;
    float off2;  ///< squared tolerance off the line
  };
  /// Two hull colours' plane: the inverse of their Gram matrix.
  struct Pair {
    size_t i, j;
    float inv00, inv01, inv11;
    float off2;
  };
  [[nodiscard]] bool whitened(const uint8_t* bgr, const uint8_t* water_bgr, cv::Vec3f& z) const;
  [[nodiscard]] bool on_a_line(const cv::Vec3f& z, const uint8_t* water_bgr, double share_scale) const;
  [[nodiscard]] bool on_a_plane(const cv::Vec3f& z, const uint8_t* water_bgr) const;
  [[nodiscard]] float min_share(const cv::Vec3f& z, const uint8_t* water_bgr, double share_scale) const;

  std::vector<Line> lines_;
  std::vector<Pair> pairs_;
  cv::Vec3f inv_spread_;
  PixelRuleOptions options_;
};

/// Learns the hull colours of the boats at `points_px` (label positions on `frame_bgr`, fitted `water`): for
/// each point, the region that differs from the water around it; the pixels of its thick part (distance
/// transform at least 0.7 of its value at the point, so that a thin wake or glint touching the hull is
/// left out) are clustered (k-means, two colours: hull and cabin or marker, or hull and a glint lying on
/// it); a colour is kept if it holds an eighth of them and is centred within 0.2 region lengths of the
/// point (a glint on the hull is off centre). Points with no such region are skipped. `boat_length_px`
/// receives the median long side of the regions (0 if none).
[[nodiscard]] HullAppearance learn_hull_appearance(const cv::Mat& frame_bgr, const WaterModel& water,
                                                   const std::vector<Point2>& points_px,
                                                   const PixelRuleOptions& options, double& boat_length_px);

}  // namespace flotilla::video
