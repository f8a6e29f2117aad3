// Synthetic overhead video of a recording: textured water of any colour, sun glint, oriented hulls of any
// colour with wakes and optional shadows, optional camera drift, vignetting, blur, sensor noise and strong
// JPEG compression; writes the video and `<video>.truth.csv` (see truth_file.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "kb/status.h"
#include "verify/video/boat_painter.h"
#include "verify/video/marker_palette.h"
#include "verify/video/recording.h"
#include "verify/video/truth_file.h"
#include "verify/video/water_texture.h"

namespace flotilla::video {

/// How much clutter the water carries.
enum class NoiseLevel {
  kNone,   ///< faint texture only
  kGlint,  ///< texture plus sun glint (some glints boat-sized)
  kFull,   ///< stronger texture, glint and per-pixel sensor noise
};

/// How vehicles are told apart in the picture.
enum class MarkerMode {
  kNone,  ///< plain hulls: every boat looks alike
  kId,    ///< vehicle k of the recording carries marker_palette()[k] on its deck (plain beyond the palette)
};

/// Render settings; the defaults are the CLI defaults.
struct RenderOptions {
  double px_per_m = 20.0;
  double fps = 10.0;
  double boat_length_m = 1.1;
  double boat_beam_m = 0.5;
  NoiseLevel noise = NoiseLevel::kGlint;
  double drift_px = 0.0;  ///< camera drift amplitude; 0 = fixed camera
  int blur_px = 0;        ///< Gaussian blur kernel (made odd); 0 or 1 = none
  int width_px = 0;       ///< 0 = fit the recording's extent plus a margin
  int height_px = 0;
  uint64_t seed = 1;
  std::vector<double> truth_radii_m = {1.5, 3.0, 5.0};
  MarkerMode markers = MarkerMode::kNone;
  HullPaint hull;                                      ///< hull and cabin colours (dark by default)
  cv::Scalar water_bgr = WaterTexture::default_bgr();  ///< the water's mean colour
  bool shadows = false;   ///< each hull casts a shadow (water 25 % darker), down and to the right
  double vignette = 0.0;  ///< 0..0.9: brightness lost in the image corners (lens vignetting)
  int jpeg_quality = 0;   ///< 1..100: every frame passes through JPEG at this quality; 0 = not
};

/// What a render produced.
struct RenderSummary {
  int frames = 0;
  int width_px = 0;
  int height_px = 0;
  std::string truth_path;
  /// With markers: the colour table as analyze --markers reads it ("vip=violet,p1=red,..."; the first VIP and
  /// photographer are named by role, others by agent); empty without markers.
  std::string marker_table;
};

/// Renders `recording` to `out_path` (.avi = MJPG, .mp4 = mp4v) and writes `out_path`.truth.csv.
/// Fails naming the option or path: bad option values, an unsupported extension, a writer that cannot open,
/// or a recording with fewer than one frame.
[[nodiscard]] Status render_video(const Recording& recording, const RenderOptions& options,
                                  const std::string& out_path, RenderSummary& summary);

/// Computes the truth for every frame of `recording` rendered with `options` (no video is written).
[[nodiscard]] Status compute_truth(const Recording& recording, const RenderOptions& options, TruthTable& out);

}  // namespace flotilla::video
