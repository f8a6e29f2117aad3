#include "verify/video/coverage_analyzer.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "tests/verify_video/crossing_scenario.h"
#include "verify/video/renderer.h"
#include "verify/video/truth_file.h"
#include "verify/video/water_texture.h"

namespace flotilla::video {
namespace {

const std::vector<double> kRadii = {1.5, 3.0, 4.0, 5.0};

class CoverageAnalyzerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = (std::filesystem::temp_directory_path() / "flotilla_coverage_test").string();
    std::filesystem::create_directories(dir);
  }

  /// Renders the crossing scenario with `options`, reads its truth, and seeds labels from the first frame.
  /// "cross" starts half a frame's travel on, so that no frame is at exact tangency: there the smallest error
  /// would flip the frame, and the fixture's 161 frames make each frame 0.6 percentage points.
  void render(RenderOptions options, const std::string& name, double phase_m = 0.05) {
    options.truth_radii_m = kRadii;
    video = dir + "/" + name;
    RenderSummary summary;
    ASSERT_TRUE(render_video(testing::crossing_recording(16.0, 0.1, phase_m), options, video, summary).ok());
    ASSERT_TRUE(read_truth(summary.truth_path, truth).ok());
    labels.clear();
    label_agent.clear();
    for (size_t i = 0; i < truth.agents.size(); ++i) {
      if (truth.roles[i] == Role::kOther) continue;
      const std::string label = truth.roles[i] == Role::kVip            ? "vip"
                                : truth.roles[i] == Role::kPhotographer ? "photographer"
                                                                        : truth.agents[i];
      labels.push_back({label, *truth.frames[0].vehicle_px[i]});
      label_agent.push_back(i);
    }
  }

  /// Frames in which some label's nearest true vehicle is a different one.
  int identity_swaps(const CoverageAnalysis& a) const {
    int swaps = 0;
    for (size_t k = 0; k < a.frames.size(); ++k) {
      for (size_t l = 0; l < labels.size(); ++l) {
        const Point2 p = a.frames[k].positions_px[l];
        size_t nearest = 0;
        double best = 1e300;
        for (size_t i = 0; i < truth.agents.size(); ++i) {
          const auto& q = truth.frames[k].vehicle_px[i];
          if (!q) continue;
          const double d = std::hypot(p.x - q->x, p.y - q->y);
          if (d < best) {
            best = d;
            nearest = i;
          }
        }
        swaps += nearest != label_agent[l];
      }
    }
    return swaps;
  }

  void expect_coverage_matches_truth(const CoverageAnalysis& a, double tolerance = 0.01) const {
    ASSERT_EQ(a.frames.size(), truth.frames.size());
    for (size_t r = 0; r < kRadii.size(); ++r) {
      EXPECT_NEAR(a.coverage(r), truth.coverage(r), tolerance)
          << "radius " << kRadii[r] << " px_per_m " << a.px_per_m;
    }
  }

  AnalyzeOptions options() const {
    AnalyzeOptions o;
    o.radii_m = kRadii;
    o.labels = labels;
    return o;
  }

  std::string dir;
  std::string video;
  TruthTable truth;
  std::vector<VehicleLabel> labels;
  std::vector<size_t> label_agent;
};

// Tests that on a clean video the coverage per radius matches the truth within 1 point, with no identity
// swap.
TEST_F(CoverageAnalyzerTest, CleanVideoMatchesTruth) {
  RenderOptions r;
  r.noise = NoiseLevel::kNone;
  render(r, "clean.avi");
  CoverageAnalysis a;
  ASSERT_TRUE(analyze_video(video, options(), a).ok());
  expect_coverage_matches_truth(a);
  EXPECT_NEAR(truth.coverage(2), 0.5, 0.01);  // the fixture's radius 4 is blocked half of the time
  EXPECT_EQ(identity_swaps(a), 0);
  EXPECT_NEAR(a.px_per_m, 20.0, 0.6);  // the sub-pixel hull length reads 20.12 here
  EXPECT_TRUE(a.scale_estimated);
}

// Tests that sun glint and a drifting camera leave the coverage within 1 point of the truth.
TEST_F(CoverageAnalyzerTest, GlintAndDriftMatchTruth) {
  RenderOptions r;
  r.noise = NoiseLevel::kGlint;
  r.drift_px = 6.0;
  r.seed = 11;
  render(r, "glint.avi");
  CoverageAnalysis a;
  ASSERT_TRUE(analyze_video(video, options(), a).ok());
  expect_coverage_matches_truth(a);
  EXPECT_EQ(identity_swaps(a), 0);
}

// Tests that full noise, blur and drift in an MP4 still give coverage within 1 point of the truth.
TEST_F(CoverageAnalyzerTest, FullNoiseBlurMatchTruth) {
  RenderOptions r;
  r.noise = NoiseLevel::kFull;
  r.drift_px = 6.0;
  r.blur_px = 3;
  r.seed = 5;
  render(r, "full.mp4");
  CoverageAnalysis a;
  ASSERT_TRUE(analyze_video(video, options(), a).ok());
  expect_coverage_matches_truth(a);
}

/// One kind of footage: hull colour, water colour and camera defects.
struct Footage {
  const char* name;
  cv::Scalar hull_bgr;
  cv::Scalar water_bgr = WaterTexture::default_bgr();
  bool shadows = false;
  double vignette = 0.0;
  int jpeg_quality = 0;
};

class FootageTest : public CoverageAnalyzerTest, public ::testing::WithParamInterface<Footage> {};

// Tests that hulls lighter, darker or of another hue than the water, under glint, sensor noise and drift,
// and with other water colours, shadows, vignetting or strong JPEG compression, give a scale within 3 % of
// the known one and coverage within one frame of the truth at each of a radius's two boundaries (2 of 161
// frames). This fixture spends much of its time near boundaries: a 1 % scale error moves the 5 m boundary by
// 1 px, half a frame's travel, so 1 point (1.6 frames) would demand under 1 %; the recorded-mission test
// (tests/verify_sil) holds the same kinds of hull to 1 point.
TEST_P(FootageTest, CoverageAndScaleMatchTruth) {
  const Footage& f = GetParam();
  RenderOptions r;
  r.noise = NoiseLevel::kFull;
  r.drift_px = 4.0;
  r.seed = 17;
  r.hull = HullPaint::of(f.hull_bgr);
  r.water_bgr = f.water_bgr;
  r.shadows = f.shadows;
  r.vignette = f.vignette;
  r.jpeg_quality = f.jpeg_quality;
  render(r, std::string(f.name) + ".avi");
  CoverageAnalysis a;
  const Status s = analyze_video(video, options(), a);
  ASSERT_TRUE(s.ok()) << s.message();
  expect_coverage_matches_truth(a, 2.0 / 161.0 + 1e-9);
  EXPECT_NEAR(a.px_per_m / r.px_per_m, 1.0, 0.03) << "px_per_m " << a.px_per_m;
  EXPECT_EQ(a.scale_distrust, "");  // no false alarm on footage the scale is right for
  EXPECT_EQ(identity_swaps(a), 0);
}

INSTANTIATE_TEST_SUITE_P(
    Hulls, FootageTest,
    ::testing::Values(
        Footage{"dark", cv::Scalar(48, 44, 40)}, Footage{"light", cv::Scalar(232, 236, 238)},
        Footage{"orange", cv::Scalar(40, 90, 220)},
        Footage{"light_on_dark_water", cv::Scalar(232, 236, 238), cv::Scalar(70, 60, 30)},
        Footage{"dark_on_brown_water", cv::Scalar(48, 44, 40), cv::Scalar(60, 110, 140)},
        Footage{"light_shadows_vignette", cv::Scalar(232, 236, 238), WaterTexture::default_bgr(), true, 0.5},
        Footage{"dark_shadows_vignette", cv::Scalar(48, 44, 40), WaterTexture::default_bgr(), true, 0.5},
        Footage{"dark_jpeg20", cv::Scalar(48, 44, 40), WaterTexture::default_bgr(), false, 0.3, 20},
        Footage{"light_jpeg20", cv::Scalar(232, 236, 238), WaterTexture::default_bgr(), false, 0.3, 20}),
    [](const ::testing::TestParamInfo<Footage>& p) { return std::string(p.param.name); });

// Tests that labels given on a later frame (--labels-frame) skip the unusable frames before it: a video whose
// first 8 frames are blank grey is analyzed from frame 8 with that frame's labels, within 1 point of the
// truth over the same frames.
TEST_F(CoverageAnalyzerTest, LabelsOnALaterFrame) {
  RenderOptions r;
  r.noise = NoiseLevel::kGlint;
  r.hull = HullPaint::of(cv::Scalar(232, 236, 238));
  render(r, "later.avi");
  constexpr int kBlank = 8;
  const std::string spoiled = dir + "/spoiled.avi";
  cv::Size size;
  {
    cv::VideoCapture in(video, cv::CAP_FFMPEG);
    ASSERT_TRUE(in.isOpened());
    cv::Mat frame;
    ASSERT_TRUE(in.read(frame));
    size = frame.size();
    cv::VideoWriter out(spoiled, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0,
                        frame.size());
    ASSERT_TRUE(out.isOpened());
    for (int k = 0; !frame.empty(); ++k) {
      if (k < kBlank) frame.setTo(cv::Scalar(128, 128, 128));
      out.write(frame);
      if (!in.read(frame)) break;
    }
  }
  AnalyzeOptions o = options();
  CoverageAnalysis a;
  ASSERT_FALSE(analyze_video(spoiled, o, a).ok());  // nothing to see on frame 0
  for (size_t l = 0; l < labels.size(); ++l)
    o.labels[l].seed_px = *truth.frames[kBlank].vehicle_px[label_agent[l]];
  o.labels_frame = kBlank;
  const Status s = analyze_video(spoiled, o, a);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(a.frames.size(), truth.frames.size() - kBlank);
  EXPECT_EQ(a.frames.front().frame, kBlank);
  for (size_t radius = 0; radius < kRadii.size(); ++radius) {
    double covered = 0.0;
    for (size_t k = kBlank; k < truth.frames.size(); ++k) covered += truth.frames[k].covered[radius];
    EXPECT_NEAR(a.coverage(radius), covered / static_cast<double>(a.frames.size()), 0.01)
        << kRadii[radius] << " m, px_per_m " << a.px_per_m;
  }
  o.labels_frame = 1000;
  const Status past = analyze_video(spoiled, o, a);
  ASSERT_FALSE(past.ok());
  EXPECT_EQ(past.message(), "--labels-frame: the video has only 161 frames");
  // A label off the frame is named, not reported as water.
  o.labels_frame = kBlank;
  o.labels[1].seed_px = {-5.0, 3.5};
  const Status off = analyze_video(spoiled, o, a);
  ASSERT_FALSE(off.ok());
  EXPECT_EQ(off.message(), "--labels: " + o.labels[1].name + "@-5,3.5 lies outside the " +
                               std::to_string(size.width) + "x" + std::to_string(size.height) + " frame");
}

// Tests that a given --px-per-m is used as is and the outputs (csv files, samples) are written.
TEST_F(CoverageAnalyzerTest, WritesOutputs) {
  RenderOptions r;
  r.noise = NoiseLevel::kNone;
  render(r, "outputs.avi");
  AnalyzeOptions o = options();
  o.px_per_m = 20.0;
  o.out_dir = dir + "/out";
  o.samples = 3;
  o.max_frames = 30;
  o.scenario = "crossing";
  std::filesystem::remove_all(o.out_dir);
  CoverageAnalysis a;
  ASSERT_TRUE(analyze_video(video, o, a).ok());
  EXPECT_FALSE(a.scale_estimated);
  EXPECT_DOUBLE_EQ(a.px_per_m, 20.0);
  EXPECT_EQ(a.frames.size(), 30u);
  std::ifstream coverage(o.out_dir + "/coverage.csv");
  std::string header, row;
  std::getline(coverage, header);
  std::getline(coverage, row);
  EXPECT_EQ(header, "scenario,frames,px_per_m,coverage_1.5m,coverage_3m,coverage_4m,coverage_5m");
  EXPECT_EQ(row.rfind("crossing,30,20.0000,", 0), 0u) << row;
  std::ifstream frames(o.out_dir + "/frames.csv");
  int lines = 0;
  for (std::string line; std::getline(frames, line);) ++lines;
  EXPECT_EQ(lines, 31);
  int pngs = 0;
  for (const auto& e : std::filesystem::directory_iterator(o.out_dir)) pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, 3);
  const std::string table = format_coverage_table({a});
  EXPECT_NE(table.find("crossing"), std::string::npos);
  EXPECT_NE(table.find("r=1.5m"), std::string::npos);
}

// Tests that --annotate, like --out, makes the directory it writes into.
TEST_F(CoverageAnalyzerTest, AnnotateMakesItsDirectory) {
  RenderOptions r;
  r.noise = NoiseLevel::kNone;
  render(r, "annotate.avi");
  AnalyzeOptions o = options();
  o.max_frames = 5;
  std::filesystem::remove_all(dir + "/new");
  o.annotated_video = dir + "/new/sub/annotated.avi";
  CoverageAnalysis a;
  const Status s = analyze_video(video, o, a);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_GT(std::filesystem::file_size(o.annotated_video), 0u);
}

// Tests that a missing video is one clear error naming the file.
TEST_F(CoverageAnalyzerTest, MissingVideoIsClearError) {
  AnalyzeOptions o;
  o.labels = {{"vip", {1, 1}}, {"photographer", {5, 5}}};
  CoverageAnalysis a;
  const Status s = analyze_video(dir + "/nope.avi", o, a);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "video '" + dir + "/nope.avi': cannot open (missing or unreadable)");
}

// Tests that a file that is not a video is refused naming the file.
TEST_F(CoverageAnalyzerTest, NotAVideoIsClearError) {
  const std::string path = dir + "/text.avi";
  std::ofstream(path) << "not a video\n";
  AnalyzeOptions o;
  o.labels = {{"vip", {1, 1}}, {"photographer", {5, 5}}};
  CoverageAnalysis a;
  const Status s = analyze_video(path, o, a);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("video '" + path + "'"), std::string::npos);
}

}  // namespace
}  // namespace flotilla::video
