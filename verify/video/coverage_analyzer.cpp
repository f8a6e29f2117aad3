#include "verify/video/coverage_analyzer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <utility>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "verify/video/annotation.h"
#include "verify/video/boat_segmenter.h"
#include "verify/video/identity_tracker.h"
#include "verify/video/scale_estimator.h"

namespace flotilla::video {
namespace {

Status check_options(const AnalyzeOptions& o) {
  if (auto s = check_labels(o.labels); !s) return s;
  if (o.radii_m.empty()) return Status::error("--radii: need at least one radius");
  for (double r : o.radii_m) {
    if (!(r > 0.0)) return Status::error("--radii: every radius must be > 0 metres");
  }
  if (!(o.boat_length_m > 0.0)) return Status::error("--boat-length-m: must be > 0");
  if (!(o.px_per_m >= 0.0)) return Status::error("--px-per-m: must be > 0");
  if (o.samples < 0) return Status::error("--samples: must be >= 0");
  if (o.max_frames < 0) return Status::error("--max-frames: must be >= 0");
  if (o.labels_frame < 0) return Status::error("--labels-frame: must be >= 0");
  for (const auto& m : o.markers) {
    const auto named = [&m](const VehicleLabel& l) { return l.name == m.label; };
    if (std::none_of(o.labels.begin(), o.labels.end(), named))
      return Status::error("--markers: '" + m.label + "' is not one of the --labels names");
    if (m.colour >= marker_palette().size()) return Status::error("--markers: colour index out of range");
  }
  return Status();
}

/// The marker table's entries as track (label) indices.
std::vector<size_t> marker_tracks(const std::vector<MarkerEntry>& table,
                                  const std::vector<VehicleLabel>& labels) {
  std::vector<size_t> out;
  for (const auto& m : table) {
    out.push_back(
        static_cast<size_t>(std::find_if(labels.begin(), labels.end(),
                                         [&m](const VehicleLabel& l) { return l.name == m.label; }) -
                            labels.begin()));
  }
  return out;
}

/// Which labels play which part, by name.
struct Roles {
  std::optional<size_t> vip;
  std::optional<size_t> photographer;
  std::vector<size_t> protectors;
};

Roles roles_of(const std::vector<VehicleLabel>& labels) {
  Roles r;
  for (size_t i = 0; i < labels.size(); ++i) {
    if (labels[i].name == "vip") {
      r.vip = i;
    } else if (labels[i].name == "photographer") {
      r.photographer = i;
    } else {
      r.protectors.push_back(i);
    }
  }
  return r;
}

std::vector<bool> blocked_per_radius(const Roles& roles, const std::vector<Point2>& positions_px,
                                     const std::vector<double>& radii_px) {
  std::vector<Point2> protectors;
  for (size_t i : roles.protectors) protectors.push_back(positions_px[i]);
  std::vector<bool> out;
  for (double r : radii_px) {
    out.push_back(
        line_of_sight_blocked(positions_px[*roles.photographer], positions_px[*roles.vip], protectors, r));
  }
  return out;
}

std::vector<double> radii_px(const std::vector<double>& radii_m, double px_per_m) {
  std::vector<double> out;
  for (double r : radii_m) out.push_back(r * px_per_m);
  return out;
}

Status write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) return Status::error("--out: cannot write " + path);
  out << text;
  out.flush();
  if (!out) return Status::error("--out: write failed for " + path);
  return Status();
}

std::string coverage_csv(const CoverageAnalysis& a) {
  std::string text = "scenario,frames,px_per_m";
  for (double r : a.radii_m) text += ",coverage_" + radius_label(r);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "\n%s,%zu,%.4f", a.scenario.c_str(), a.frames.size(), a.px_per_m);
  text += buffer;
  for (size_t r = 0; r < a.radii_m.size(); ++r) {
    std::snprintf(buffer, sizeof buffer, ",%.4f", a.coverage(r));
    text += buffer;
  }
  return text + "\n";
}

std::string frames_csv(const CoverageAnalysis& a) {
  std::string text = "frame";
  for (const auto& name : a.names) text += "," + name + ".x_px," + name + ".y_px";
  text += ",lost_tracks,merged_tracks,fixed_tracks";
  for (double r : a.radii_m) text += ",blocked_" + radius_label(r);
  text += "\n";
  char buffer[64];
  for (const auto& f : a.frames) {
    text += std::to_string(f.frame);
    for (const auto& p : f.positions_px) {
      std::snprintf(buffer, sizeof buffer, ",%.3f,%.3f", p.x, p.y);
      text += buffer;
    }
    text += "," + std::to_string(f.lost_tracks) + "," + std::to_string(f.merged_tracks) + "," +
            std::to_string(f.fixed_tracks);
    for (bool b : f.blocked) text += b ? ",1" : ",0";
    text += "\n";
  }
  return text;
}

std::string stem_of(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

}  // namespace

double CoverageAnalysis::coverage(size_t radius_index) const {
  if (frames.empty()) return 0.0;
  const auto n = std::count_if(frames.begin(), frames.end(),
                               [radius_index](const AnalyzedFrame& f) { return f.blocked.at(radius_index); });
  return static_cast<double>(n) / static_cast<double>(frames.size());
}

Status analyze_video(const std::string& video_path, const AnalyzeOptions& options, CoverageAnalysis& out) {
  if (auto s = check_options(options); !s) return s;
  out = CoverageAnalysis{};
  out.scenario = options.scenario.empty() ? stem_of(video_path) : options.scenario;
  out.radii_m = options.radii_m;
  for (const auto& l : options.labels) out.names.push_back(l.name);
  {
    std::error_code ec;
    std::ifstream probe(video_path, std::ios::binary);
    if (!std::filesystem::is_regular_file(video_path, ec) || !probe) {
      return Status::error("video '" + video_path + "': cannot open (missing or unreadable)");
    }
  }
  cv::VideoCapture capture(video_path, cv::CAP_FFMPEG);
  if (!capture.isOpened()) return Status::error("video '" + video_path + "': not a video FFmpeg can read");
  const double reported = capture.get(cv::CAP_PROP_FRAME_COUNT);
  int planned = reported > 0 ? std::max(0, static_cast<int>(reported) - options.labels_frame) : 0;
  if (options.max_frames > 0)
    planned = planned > 0 ? std::min(planned, options.max_frames) : options.max_frames;
  std::vector<int> sample_frames;
  for (int i = 0; i < options.samples && planned > 0; ++i) {
    sample_frames.push_back(static_cast<int>((i + 0.5) * planned / options.samples));
  }
  std::vector<std::pair<int, cv::Mat>> samples;

  const Roles roles = roles_of(options.labels);
  BoatSegmenter segmenter;
  IdentityTracker tracker;
  ScaleEstimator scale;
  std::vector<MarkerEntry> table;
  if (options.use_markers)
    table = options.markers.empty() ? default_marker_table(out.names) : options.markers;
  const std::vector<size_t> table_track = marker_tracks(table, options.labels);
  std::vector<IdentityFix> fixes;
  std::optional<cv::VideoWriter> annotated;
  std::vector<Point2> label_points;
  for (const auto& l : options.labels) label_points.push_back(l.seed_px);
  // Deck markers are colours known to be on hulls; the palette is made for dark hulls, so that one too (the
  // learned colours of a marked boat are its marker's: the marker covers its middle).
  std::vector<cv::Vec3b> known_colours;
  if (options.use_markers) {
    known_colours.emplace_back(48, 44, 40);
    for (const auto& m : marker_palette()) {
      known_colours.emplace_back(static_cast<uint8_t>(m.bgr[0]), static_cast<uint8_t>(m.bgr[1]),
                                 static_cast<uint8_t>(m.bgr[2]));
    }
  }
  cv::Mat frame;
  int index = 0;
  while ((options.max_frames == 0 || static_cast<int>(out.frames.size()) < options.max_frames) &&
         capture.read(frame) && !frame.empty()) {
    if (index < options.labels_frame) {  // footage before the labels is not analyzed
      ++index;
      continue;
    }
    if (index == options.labels_frame) {
      for (const auto& l : options.labels) {
        if (l.seed_px.x < 0 || l.seed_px.y < 0 || l.seed_px.x >= frame.cols || l.seed_px.y >= frame.rows) {
          char where[96];
          std::snprintf(where, sizeof where, "@%g,%g lies outside the %dx%d frame", l.seed_px.x, l.seed_px.y,
                        frame.cols, frame.rows);
          return Status::error("--labels: " + l.name + where);
        }
      }
    }
    if (index == options.labels_frame && !segmenter.learn(frame, label_points, known_colours)) {
      return Status::error("--labels: nothing differs from the water near any label on frame " +
                           std::to_string(index));
    }
    const std::vector<Blob> blobs = segmenter.segment(frame);
    if (index == options.labels_frame) {
      if (auto s = tracker.start(options.labels, blobs, index); !s) return s;
    } else {
      fixes.clear();
      if (!table.empty()) {
        for (const MarkerSighting& m : find_markers(frame, blobs, table))
          fixes.push_back({table_track[m.entry], m.blob, m.position_px});
      }
      tracker.update(blobs, fixes);
    }
    segmenter.set_expected_boat_area_px(tracker.single_boat_area_px());
    const auto& owners = tracker.blob_owners();
    for (size_t j = 0; j < blobs.size(); ++j) {
      const double ratio = blobs[j].area_px / std::max(1.0, tracker.single_boat_area_px());
      if (owners[j] == 1 && !blobs[j].touches_border && ratio > 0.7 && ratio < 1.3) {
        scale.add_long_axis_px(blobs[j].length_px > 0.0 ? blobs[j].length_px : blobs[j].long_axis_px);
      }
    }
    AnalyzedFrame record;
    record.frame = index;
    for (const Track& t : tracker.tracks()) {
      record.positions_px.push_back(t.position_px);
      record.lost_tracks += t.lost;
      record.merged_tracks += t.merged;
      record.fixed_tracks += t.fixed;
    }
    const int analyzed = static_cast<int>(out.frames.size());
    const bool sampled =
        std::find(sample_frames.begin(), sample_frames.end(), analyzed) != sample_frames.end();
    if (sampled) samples.emplace_back(analyzed, frame.clone());
    if (!options.annotated_video.empty()) {
      const double current_scale = options.px_per_m > 0.0
                                       ? options.px_per_m
                                       : scale.px_per_m(options.boat_length_m)
                                             .value_or(tracker.boat_length_px() / options.boat_length_m);
      if (!annotated) {
        const bool mp4 = options.annotated_video.ends_with(".mp4");
        const int fourcc =
            mp4 ? cv::VideoWriter::fourcc('m', 'p', '4', 'v') : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
        const double fps = capture.get(cv::CAP_PROP_FPS) > 0 ? capture.get(cv::CAP_PROP_FPS) : 10.0;
        // Like --out, --annotate makes its directory.
        const auto parent = std::filesystem::path(options.annotated_video).parent_path();
        std::error_code ec;
        if (!parent.empty()) std::filesystem::create_directories(parent, ec);
        annotated.emplace(options.annotated_video, cv::CAP_FFMPEG, fourcc, fps, frame.size(), true);
        if (!annotated->isOpened())
          return Status::error("--annotate: cannot write " + options.annotated_video);
      }
      const auto rpx = radii_px(options.radii_m, current_scale);
      FrameAnnotation a{
          out.names, record.positions_px, {}, rpx, blocked_per_radius(roles, record.positions_px, rpx),
          index};
      for (const Track& t : tracker.tracks()) a.lost.push_back(t.lost);
      draw_annotation(frame, a);
      annotated->write(frame);
    }
    out.frames.push_back(std::move(record));
    ++index;
  }
  if (out.frames.empty()) {
    return Status::error(index > 0 ? "--labels-frame: the video has only " + std::to_string(index) + " frames"
                                   : "video '" + video_path + "': no frames could be decoded");
  }

  out.scale_estimated = options.px_per_m <= 0.0;
  out.boat_length_px = scale.long_axis_px().value_or(0.0);
  if (out.scale_estimated) {
    const auto estimated = scale.px_per_m(options.boat_length_m);
    if (!estimated) {
      return Status::error("video '" + video_path +
                           "': no whole single boat seen to estimate the scale; give --px-per-m");
    }
    out.px_per_m = *estimated;
    out.scale_distrust = scale.distrust();
  } else {
    out.px_per_m = options.px_per_m;
  }
  const auto rpx = radii_px(options.radii_m, out.px_per_m);
  for (auto& f : out.frames) f.blocked = blocked_per_radius(roles, f.positions_px, rpx);

  if (options.out_dir.empty()) return Status();
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) return Status::error("--out: cannot create directory " + options.out_dir + ": " + ec.message());
  if (auto s = write_text(options.out_dir + "/coverage.csv", coverage_csv(out)); !s) return s;
  if (auto s = write_text(options.out_dir + "/frames.csv", frames_csv(out)); !s) return s;
  for (auto& [k, image] : samples) {
    const AnalyzedFrame& f = out.frames[static_cast<size_t>(k)];
    FrameAnnotation a{out.names, f.positions_px, {}, rpx, f.blocked, f.frame};
    a.lost.assign(out.names.size(), false);
    draw_annotation(image, a);
    char name[64];
    std::snprintf(name, sizeof name, "/sample_%06d.png", f.frame);
    if (!cv::imwrite(options.out_dir + name, image))
      return Status::error("--out: cannot write " + options.out_dir + name);
  }
  return Status();
}

std::string format_coverage_table(const std::vector<CoverageAnalysis>& rows) {
  if (rows.empty()) return "";
  std::string text =
      "Coverage: fraction of frames with the photographer's line of sight to the VIP blocked\n";
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, "%-24s %7s %9s", "scenario", "frames", "px_per_m");
  text += buffer;
  for (double r : rows.front().radii_m) {
    std::snprintf(buffer, sizeof buffer, " %9s", ("r=" + radius_label(r)).c_str());
    text += buffer;
  }
  text += "\n";
  for (const auto& a : rows) {
    std::snprintf(buffer, sizeof buffer, "%-24s %7zu %8.2f%s", a.scenario.c_str(), a.frames.size(),
                  a.px_per_m, a.scale_estimated ? "*" : " ");
    text += buffer;
    for (size_t r = 0; r < a.radii_m.size(); ++r) {
      std::snprintf(buffer, sizeof buffer, " %8.1f%%", 100.0 * a.coverage(r));
      text += buffer;
    }
    text += "\n";
  }
  text += "(* scale estimated from the boat length)\n";
  return text;
}

}  // namespace flotilla::video
