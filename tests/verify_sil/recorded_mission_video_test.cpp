// End-to-end video validation of a recorded SIL Paparazzi mission (issue #8): `flotilla sil` records it,
// `flotilla video render` draws it (plain hulls, and with colour markers), `flotilla video analyze` tracks
// it; the analyzed coverage per radius must be within 1 percentage point of the truth from the true poses,
// and with markers no identity may stray to another boat on the clean video.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/test_files.h"
namespace {

using flotilla::testing::make_temp_dir;
using flotilla::testing::run_shell;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

/// Records a 60 s SIL Paparazzi mission into `dir`/m; false (with the output as a test failure) if it fails.
bool record_mission(const std::string& dir) {
  int code = 0;
  const std::string out =
      run_shell(std::string(FLOTILLA_PATH) + " sil " + FLOTILLA_SOURCE_DIR +
                    "/scenarios/paparazzi-line.conf --set mission.duration_s=60 --out " + dir + "/m",
                &code);
  EXPECT_EQ(code, 0) << out;
  return code == 0;
}

/// What one render + analyze of the recording gave.
struct VideoCheck {
  size_t frames = 0;
  size_t compared = 0;        ///< tracked positions compared with the truth
  size_t swapped_frames = 0;  ///< frames with an identity nearer another boat than its own
  double px_per_m = 0.0;      ///< the analyzer's scale
};

/// Renders the recording in `dir`/m with `render_options`, analyzes the video with labels from the first
/// frame's truth (in the truth file's column order, which the default marker table follows) and
/// `analyze_options`, checks the coverage per radius against the truth within 1 percentage point, and counts
/// identity swaps: frames where a tracked identity sits more than a boat length (22 px at 20 px/m) from its
/// own boat and nearer to another one.
VideoCheck check_video(const std::string& dir, const std::string& render_options,
                       const std::string& analyze_options) {
  VideoCheck result;
  int code = 0;
  std::string out = run_shell(
      std::string(FLOTILLA_PATH) + " video render " + dir + "/m --out " + dir + "/m.avi " + render_options,
      &code);
  EXPECT_EQ(code, 0) << out;
  std::ifstream truth(dir + "/m.avi.truth.csv");
  std::string line;
  std::getline(truth, line);
  const std::vector<std::string> header = split(line);
  std::vector<double> covered(3, 0.0);
  std::string labels;
  std::vector<std::vector<std::string>> truth_rows;
  while (std::getline(truth, line)) {
    truth_rows.push_back(split(line));
    const std::vector<std::string>& f = truth_rows.back();
    for (size_t r = 0; r < 3; ++r) covered[r] += std::stod(f[2 + r]);
    if (truth_rows.size() == 1) {
      for (size_t i = 5; i + 1 < f.size(); i += 2) {
        labels += " " + header[i].substr(0, header[i].find('.')) + "@" + f[i] + "," + f[i + 1];
      }
    }
  }
  result.frames = truth_rows.size();
  EXPECT_GT(result.frames, 500u);
  out = run_shell(std::string(FLOTILLA_PATH) + " video analyze " + dir + "/m.avi --labels" + labels +
                      " --boat-length-m 1.1 --radii 1.5,3,5 --out " + dir + "/v " + analyze_options,
                  &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_EQ(out.find("warning:"), std::string::npos) << out;  // the scale is right: no false alarm
  std::ifstream coverage(dir + "/v/coverage.csv");
  std::getline(coverage, line);  // header
  std::getline(coverage, line);
  const std::vector<std::string> row = split(line);
  EXPECT_GE(row.size(), 6u) << line;
  if (row.size() < 6) return result;
  result.px_per_m = std::stod(row[2]);
  for (size_t r = 0; r < 3; ++r) {
    const double analyzed = std::stod(row[row.size() - 3 + r]);
    EXPECT_NEAR(analyzed, covered[r] / static_cast<double>(result.frames), 0.01)
        << "radius " << r << ": " << line;
  }

  std::ifstream tracked(dir + "/v/frames.csv");
  std::getline(tracked, line);
  const std::vector<std::string> tracked_header = split(line);
  for (size_t k = 0; k < truth_rows.size() && std::getline(tracked, line); ++k) {
    const auto& t = truth_rows[k];
    const auto v = split(line);
    std::vector<std::pair<double, double>> truth_px;  // per boat, in header order
    std::vector<std::pair<double, double>> tracked_px;
    for (size_t i = 5; i + 1 < header.size(); i += 2) {
      const std::string name = header[i].substr(0, header[i].find('.'));
      double tx = NAN, ty = NAN, vx = NAN, vy = NAN;
      if (i + 1 < t.size() && !t[i].empty() && !t[i + 1].empty())
        tx = std::stod(t[i]), ty = std::stod(t[i + 1]);
      for (size_t j = 1; j + 1 < tracked_header.size() && j + 1 < v.size(); ++j) {
        if (tracked_header[j] == name + ".x_px" && !v[j].empty() && !v[j + 1].empty()) {
          vx = std::stod(v[j]), vy = std::stod(v[j + 1]);
        }
      }
      truth_px.emplace_back(tx, ty);
      tracked_px.emplace_back(vx, vy);
    }
    bool swapped = false;
    for (size_t a = 0; a < tracked_px.size(); ++a) {
      if (std::isnan(tracked_px[a].first) || std::isnan(truth_px[a].first)) continue;
      ++result.compared;
      auto dist = [&](size_t b) {
        return std::hypot(tracked_px[a].first - truth_px[b].first, tracked_px[a].second - truth_px[b].second);
      };
      const double own = dist(a);
      for (size_t b = 0; b < truth_px.size() && own > 22.0; ++b) {
        if (b != a && !std::isnan(truth_px[b].first) && dist(b) < own) swapped = true;
      }
    }
    result.swapped_frames += swapped ? 1 : 0;
  }
  EXPECT_GT(result.compared, result.frames * 5) << "too few tracked positions to compare";
  return result;
}

// Tests the whole validation chain on a recorded SIL Paparazzi mission: rendered clean with plain hulls, and
// with colour markers clean, with glint, and with full noise, blur and camera drift, every analysis gives the
// coverage per radius within 1 percentage point of the truth; with markers the clean video has no identity
// swap. (Plain hulls that overlap completely cannot be told apart afterwards, and SIL boats may pass through
// each other, so their swap count is printed, not asserted.)
TEST(RecordedMissionVideo, CoverageMatchesTruthAndMarkersKeepIdentities) {
  const std::string dir = make_temp_dir("sil-video");
  ASSERT_TRUE(record_mission(dir));
  {
    SCOPED_TRACE("plain hulls, clean");
    const VideoCheck plain = check_video(dir, "--noise none", "");
    std::printf("plain hulls, clean: %zu of %zu frames with an identity nearer another boat than its own\n",
                plain.swapped_frames, plain.frames);
  }
  for (const std::string noise : {"--noise none", "--noise glint", "--noise full --drift-px 6 --blur 3"}) {
    SCOPED_TRACE("markers, " + noise);
    const VideoCheck marked = check_video(dir, noise + " --markers id", "--markers default");
    std::printf("markers, %s: %zu of %zu frames with an identity nearer another boat than its own\n",
                noise.c_str(), marked.swapped_frames, marked.frames);
    if (noise == "--noise none") {
      EXPECT_EQ(marked.swapped_frames, 0u) << "identity swaps on the clean video";
    }
  }
}

// Tests footage unlike the first renders: plain hulls lighter than the water (white), darker, and of another
// hue (orange, about as bright as the water), each with glint, sensor noise and camera drift, and light hulls
// on dark water with shadows, vignetting and strong JPEG compression. Every analysis gives the coverage per
// radius within 1 percentage point of the truth and the scale within 3 % of the render's 20 px/m.
TEST(RecordedMissionVideo, EveryKindOfHullMatchesTruth) {
  const std::string dir = make_temp_dir("sil-video-hulls");
  ASSERT_TRUE(record_mission(dir));
  for (const std::string look :
       {"--hull light", "--hull dark", "--hull orange",
        "--hull light --water 1e3a46 --shadows on --vignette 0.5 --jpeg-quality 25"}) {
    SCOPED_TRACE(look);
    const VideoCheck c = check_video(dir, "--noise full --drift-px 4 " + look, "");
    EXPECT_NEAR(c.px_per_m / 20.0, 1.0, 0.03) << "px_per_m " << c.px_per_m;
    std::printf("%s: px_per_m %.3f, %zu of %zu frames with an identity nearer another boat than its own\n",
                look.c_str(), c.px_per_m, c.swapped_frames, c.frames);
  }
}

}  // namespace
