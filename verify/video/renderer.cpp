#include "verify/video/renderer.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "verify/video/boat_painter.h"
#include "verify/video/camera.h"
#include "verify/video/glint_field.h"
#include "verify/video/water_texture.h"

namespace flotilla::video {
namespace {

constexpr double kMarginM = 3.0;      // empty water around the recording's extent when fitting the image
constexpr double kWakeSeconds = 2.4;  // how long a wake stays visible
constexpr int kWakeSamples = 12;      // points along a wake
constexpr double kWakeMinSpeedMps = 0.15;

struct Scene {
  OverheadCamera camera;
  int frames;
};

Status check_options(const RenderOptions& o) {
  if (!(o.px_per_m > 0.0 && o.px_per_m <= 1000.0)) return Status::error("--px-per-m: must be in (0, 1000]");
  if (!(o.fps > 0.0 && o.fps <= 240.0)) return Status::error("--fps: must be in (0, 240]");
  if (!(o.boat_length_m > 0.0)) return Status::error("--boat-length-m: must be > 0");
  if (!(o.boat_beam_m > 0.0 && o.boat_beam_m <= o.boat_length_m)) {
    return Status::error("--boat-beam-m: must be > 0 and at most the boat length");
  }
  if (o.drift_px < 0.0) return Status::error("--drift-px: must be >= 0");
  if (o.blur_px < 0 || o.blur_px > 51) return Status::error("--blur: must be in 0..51");
  if ((o.width_px == 0) != (o.height_px == 0)) return Status::error("--size: give both width and height");
  if (o.truth_radii_m.empty()) return Status::error("--radii: need at least one radius");
  if (!(o.vignette >= 0.0 && o.vignette <= 0.9)) return Status::error("--vignette: must be in 0..0.9");
  if (o.jpeg_quality < 0 || o.jpeg_quality > 100) return Status::error("--jpeg-quality: must be in 0..100");
  return Status();
}

Status make_scene(const Recording& recording, const RenderOptions& o, std::optional<Scene>& scene) {
  if (auto s = check_options(o); !s) return s;
  double min_x = 1e300, min_y = 1e300, max_x = -1e300, max_y = -1e300;
  for (const auto& track : recording.agents) {
    for (const auto& s : track.samples) {
      min_x = std::min(min_x, s.true_m.x);
      max_x = std::max(max_x, s.true_m.x);
      min_y = std::min(min_y, s.true_m.y);
      max_y = std::max(max_y, s.true_m.y);
    }
  }
  if (min_x > max_x) return Status::error("recording: no poses to render");
  int width = o.width_px;
  int height = o.height_px;
  if (width == 0) {
    auto fit = [&](double extent_m) {
      const double px = (extent_m + 2.0 * kMarginM) * o.px_per_m;
      return std::clamp(static_cast<int>(std::ceil(px / 16.0)) * 16, 64, 8192);
    };
    width = fit(max_x - min_x);
    height = fit(max_y - min_y);
  }
  const int frames = static_cast<int>(std::floor((recording.end_s - recording.start_s) * o.fps + 1e-6)) + 1;
  scene.emplace(Scene{
      OverheadCamera({0.5 * (min_x + max_x), 0.5 * (min_y + max_y)}, o.px_per_m, width, height, o.drift_px),
      frames});
  return Status();
}

double frame_time(const Recording& recording, const RenderOptions& o, int frame) {
  return recording.start_s + frame / o.fps;
}

}  // namespace

Status compute_truth(const Recording& recording, const RenderOptions& options, TruthTable& out) {
  std::optional<Scene> scene;
  if (auto s = make_scene(recording, options, scene); !s) return s;
  out = TruthTable{};
  out.radii_m = options.truth_radii_m;
  for (const auto& track : recording.agents) {
    out.agents.push_back(track.agent);
    out.roles.push_back(track.role);
  }
  const auto vip = out.first_with_role(Role::kVip);
  const auto photographer = out.first_with_role(Role::kPhotographer);
  for (int k = 0; k < scene->frames; ++k) {
    TruthFrame f;
    f.frame = k;
    f.t_s = frame_time(recording, options, k);
    std::vector<std::optional<PoseSample>> poses;
    std::vector<Point2> protectors_m;
    for (const auto& track : recording.agents) {
      poses.push_back(pose_at(track, f.t_s));
      const auto& p = poses.back();
      f.vehicle_px.push_back(p ? std::optional<Point2>(scene->camera.to_pixel(p->true_m, f.t_s))
                               : std::nullopt);
      if (p && track.role == Role::kProtector) protectors_m.push_back(p->true_m);
    }
    for (double r : out.radii_m) {
      const bool present = vip && photographer && poses[*vip] && poses[*photographer];
      f.covered.push_back(present && line_of_sight_blocked(poses[*photographer]->true_m, poses[*vip]->true_m,
                                                           protectors_m, r));
    }
    out.frames.push_back(std::move(f));
  }
  return Status();
}

Status render_video(const Recording& recording, const RenderOptions& options, const std::string& out_path,
                    RenderSummary& summary) {
  std::optional<Scene> scene;
  if (auto s = make_scene(recording, options, scene); !s) return s;
  const std::string ext = out_path.size() > 4 ? out_path.substr(out_path.size() - 4) : "";
  int fourcc = 0;
  if (ext == ".avi") {
    fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  } else if (ext == ".mp4") {
    fourcc = cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  } else {
    return Status::error("--out: '" + out_path + "' must end in .avi (MJPG) or .mp4 (mp4v)");
  }
  TruthTable truth;
  if (auto s = compute_truth(recording, options, truth); !s) return s;

  const OverheadCamera& camera = scene->camera;
  const cv::Size size(camera.width_px(), camera.height_px());
  cv::VideoWriter writer(out_path, cv::CAP_FFMPEG, fourcc, options.fps, size, true);
  if (!writer.isOpened()) return Status::error("--out: cannot open video writer for '" + out_path + "'");

  const double length_px = options.boat_length_m * options.px_per_m;
  const double beam_px = options.boat_beam_m * options.px_per_m;
  const double amplitude = options.noise == NoiseLevel::kNone    ? 8.0
                           : options.noise == NoiseLevel::kGlint ? 16.0
                                                                 : 28.0;
  const WaterTexture water(size.width, size.height, options.seed, amplitude, std::max(8.0, 2.5 * length_px),
                           options.water_bgr);
  cv::Mat vignette_gain;  // CV_32FC3, 1 in the centre, 1 - vignette in the corners (quadratic in the radius)
  if (options.vignette > 0.0) {
    cv::Mat gain(size, CV_32FC1);
    const double cx = 0.5 * (size.width - 1);
    const double cy = 0.5 * (size.height - 1);
    const double corner2 = cx * cx + cy * cy;
    for (int y = 0; y < size.height; ++y) {
      float* g = gain.ptr<float>(y);
      for (int x = 0; x < size.width; ++x) {
        const double r2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / corner2;
        g[x] = static_cast<float>(1.0 - options.vignette * r2);
      }
    }
    cv::cvtColor(gain, vignette_gain, cv::COLOR_GRAY2BGR);
  }
  const Point2 shadow_offset_px{0.15 * length_px, 0.15 * length_px};
  constexpr double kShadowDepth = 0.25;
  std::optional<GlintField> glints;
  if (options.noise != NoiseLevel::kNone) {
    glints.emplace(size.width, size.height, recording.start_s, recording.end_s, length_px, options.seed);
  }
  // Marker colour per vehicle, in recording order.
  std::vector<std::optional<cv::Scalar>> marker(recording.agents.size());
  std::vector<MarkerEntry> table;
  if (options.markers == MarkerMode::kId) {
    bool vip_named = false, photographer_named = false;
    for (size_t i = 0; i < recording.agents.size() && i < marker_palette().size(); ++i) {
      marker[i] = marker_palette()[i].bgr;
      const AgentTrack& a = recording.agents[i];
      std::string label = a.agent;
      if (a.role == Role::kVip && !vip_named) {
        label = "vip";
        vip_named = true;
      } else if (a.role == Role::kPhotographer && !photographer_named) {
        label = "photographer";
        photographer_named = true;
      }
      table.push_back({label, i});
    }
  }
  cv::RNG sensor_rng(options.seed * 7919 + 13);
  cv::Mat frame(size, CV_8UC3);
  cv::Mat noise;
  std::vector<uint8_t> jpeg;
  std::vector<Point2> trail;
  for (int k = 0; k < scene->frames; ++k) {
    const double t = frame_time(recording, options, k);
    water.paint(frame, t);
    if (glints) glints->paint(frame, t);
    for (const auto& track : recording.agents) {
      trail.clear();
      for (int i = 0; i <= kWakeSamples; ++i) {
        const double ti = t - kWakeSeconds * i / kWakeSamples;
        const auto p = pose_at(track, ti);
        if (!p || p->speed_mps < kWakeMinSpeedMps) break;
        const Point2 stern{p->true_m.x - 0.5 * options.boat_length_m * std::cos(p->true_heading_rad),
                           p->true_m.y - 0.5 * options.boat_length_m * std::sin(p->true_heading_rad)};
        trail.push_back(camera.to_pixel(stern, ti));
      }
      draw_wake(frame, trail, beam_px, options.water_bgr);
    }
    for (size_t i = 0; i < recording.agents.size() && options.shadows; ++i) {
      const auto p = pose_at(recording.agents[i], t);
      if (!p) continue;
      draw_shadow(frame, camera.to_pixel(p->true_m, t), camera.image_angle_rad(p->true_heading_rad, t),
                  length_px, beam_px, shadow_offset_px, kShadowDepth);
    }
    for (size_t i = 0; i < recording.agents.size(); ++i) {
      const auto p = pose_at(recording.agents[i], t);
      if (!p) continue;
      draw_hull(frame, camera.to_pixel(p->true_m, t), camera.image_angle_rad(p->true_heading_rad, t),
                length_px, beam_px, marker[i], options.hull);
    }
    if (!vignette_gain.empty()) {
      cv::Mat f;
      frame.convertTo(f, CV_32FC3);
      cv::multiply(f, vignette_gain, f);
      f.convertTo(frame, CV_8UC3);
    }
    if (options.noise == NoiseLevel::kFull) {
      noise.create(size, CV_16SC3);
      sensor_rng.fill(noise, cv::RNG::NORMAL, 0.0, 6.0);
      cv::add(frame, noise, frame, cv::noArray(), CV_8UC3);
    }
    if (options.blur_px > 1) {
      const int k_px = options.blur_px | 1;
      cv::GaussianBlur(frame, frame, cv::Size(k_px, k_px), 0.0);
    }
    if (options.jpeg_quality > 0) {  // the camera's own compression, before the container's
      cv::imencode(".jpg", frame, jpeg, {cv::IMWRITE_JPEG_QUALITY, options.jpeg_quality});
      frame = cv::imdecode(jpeg, cv::IMREAD_COLOR);
    }
    writer.write(frame);
  }
  writer.release();
  summary = RenderSummary{scene->frames, size.width, size.height, out_path + ".truth.csv",
                          format_marker_table(table)};
  return write_truth(summary.truth_path, truth);
}

}  // namespace flotilla::video
