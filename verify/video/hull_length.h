// The length of one hull seen from above, to sub-pixel precision, from how much of each pixel it covers.
//
// A pixel threshold cannot place an end that narrows to a point: the half-covered pixels of a tip stop where
// the hull is about 0.6 px wide, 0.3-0.5 px short of it, while a blunt end's are exact, so any extent of
// thresholded pixels is shape-dependent by about 0.5 px per end (5 % of a 20 px boat). Here instead:
//   1. the principal axis of the region (second moments), and the outline placed where the cover crosses
//      0.5 between 4-neighbouring pixels (linear interpolation of the cover); its extreme points along the
//      axis only place a cut `cut_in_px` in from each end;
//   2. beyond each cut, the hull's area A, its width W at the cut and how fast the width narrows outwards
//      k, all from the cover of the pixels (each pixel's cover spread over its projection on the axis, so
//      they are exact for a straight-sided end whatever the pixel grid); the end is taken for a power law
//      w(d) = W (1 - d/e)^p, which holds a point (p = 1), a round end (p = 1/2) and a square one (p = 0),
//      and is e = A W / (W^2 - k A) beyond the cut. No switch between pointed and blunt ends is needed.
// On exact-cover shapes at 16-29 px (15-26 px/m for a 1.1 m boat), random poses: bias within 0.3 px for
// kayaks (pointed at both ends), ellipses, boxes and the renderer's hull (hull_length_test.cpp).
// @see boat_segmenter.h, which computes the cover (hull_appearance.h PixelRule::cover) and the region.
#pragma once

#include <opencv2/core.hpp>

namespace flotilla::video {

/// Constants of the measurement, pixels.
struct HullLengthOptions {
  double cut_in_px = 2.5;      ///< each end is modelled beyond a cut this far in from the outline's extreme
  double width_step_px = 1.0;  ///< the width at the cut is the mean over this much of the axis
  int regrow_px = 2;           ///< the core is regrown this far into `grow_into`
};

/// The hull's length in pixels along the principal axis of its region, from `cover`.
/// `cover`: CV_32FC1, the fraction of each pixel the hull covers (any value; read clamped to 0..1);
/// `core`: CV_8UC1 of the same size, non-zero on the hull's pixels (holes filled), with a few pixels of
/// margin to the edge of the image on every side; `grow_into` (optional, CV_8UC1, same size): pixels the core
/// may be regrown into, `regrow_px` steps (a morphological opening takes 1-2 px off a pointed tip), except
/// into a band that leads away from the hull (3 px of cover >= 0.3: a wake or a glint touching it), which is
/// also left out of the outline and the ends. Pixels inside the region (all 8 neighbours in it) covered less
/// than half count as covered (a deck or cabin of another colour). Returns 0 if the region has fewer than 3
/// pixels or the inputs do not match.
[[nodiscard]] double measure_hull_length_px(const cv::Mat& cover, const cv::Mat& core,
                                            const HullLengthOptions& options = {},
                                            const cv::Mat& grow_into = cv::Mat());

}  // namespace flotilla::video
