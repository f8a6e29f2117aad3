// Analyzes an overhead video of the Paparazzi scenario: segments boats, keeps the labelled identities,
// measures the metric scale from the known boat length, and decides per frame and per protection radius
// whether the photographer's line of sight to the VIP is blocked by a protector's disk. Streams frames
// (bounded memory).
#pragma once

#include <string>
#include <vector>

#include "kb/status.h"
#include "verify/video/geometry.h"
#include "verify/video/marker_palette.h"
#include "verify/video/option_values.h"

namespace flotilla::video {

/// Analyzer settings; the defaults are the CLI defaults.
struct AnalyzeOptions {
  double boat_length_m = 1.1;  ///< known hull length, for the scale
  double px_per_m = 0.0;       ///< > 0: use this scale instead of estimating it
  std::vector<double> radii_m = {1.5, 3.0, 5.0};
  std::vector<VehicleLabel>
      labels;                   ///< identities on frame labels_frame (exactly one vip and one photographer)
  int labels_frame = 0;         ///< the frame the labels are given on; earlier frames are not analyzed
  std::string out_dir;          ///< empty: write no files
  int samples = 4;              ///< annotated sample PNGs written to out_dir
  int max_frames = 0;           ///< 0 = every frame
  std::string scenario;         ///< row name; empty = the video's file name without extension
  std::string annotated_video;  ///< non-empty: also write an annotated .avi/.mp4 here
  bool use_markers = false;     ///< identify boats by their colour markers (marker_palette.h) too
  std::vector<MarkerEntry>
      markers;  ///< colour -> label; empty with use_markers: default_marker_table(labels)
};

/// One analyzed frame.
struct AnalyzedFrame {
  int frame = 0;
  std::vector<Point2> positions_px;  ///< per label, in label order
  int lost_tracks = 0;
  int merged_tracks = 0;
  int fixed_tracks = 0;       ///< identified by their marker on this frame
  std::vector<bool> blocked;  ///< per radius
};

/// The whole analysis.
struct CoverageAnalysis {
  std::string scenario;
  std::vector<std::string> names;  ///< label names, in label order
  std::vector<double> radii_m;
  double px_per_m = 0.0;
  bool scale_estimated = false;  ///< true if px_per_m came from the boat length
  double boat_length_px = 0.0;   ///< measured long axis of one boat (0 if --px-per-m)
  std::string scale_distrust;  ///< why the estimated scale is not to be trusted, or empty (scale_estimator.h)
  std::vector<AnalyzedFrame> frames;

  /// Fraction of frames blocked at radius index `radius_index`; 0 with no frames.
  [[nodiscard]] double coverage(size_t radius_index) const;
};

/// Analyzes `video_path` with `options` into `out`, writing DIR/coverage.csv, DIR/frames.csv and
/// DIR/sample_<frame>.png when options.out_dir is set. Fails with one message naming the thing: a missing or
/// unreadable video, a file that is not a video, bad labels, a labels frame past the end, nothing that
/// differs from the water near any label, a marker table naming a label not in --labels, no boat near a
/// label, a scale that cannot be estimated (then give --px-per-m), or an output that cannot be written.
[[nodiscard]] Status analyze_video(const std::string& video_path, const AnalyzeOptions& options,
                                   CoverageAnalysis& out);

/// The paper-style table (Table III): a header and one row per analysis, one column per radius, in percent.
[[nodiscard]] std::string format_coverage_table(const std::vector<CoverageAnalysis>& rows);

}  // namespace flotilla::video
