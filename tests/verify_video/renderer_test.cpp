#include "verify/video/renderer.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "tests/verify_video/crossing_scenario.h"
#include "verify/video/boat_painter.h"

namespace flotilla::video {
namespace {

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "flotilla_renderer_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// Tests that a hull is painted with its exact cover at its nominal size: its paint adds up to the outline's
// area (a 22 x 10 px hull: 185.9 px; OpenCV's anti-aliased fill painted about 0.7 px beyond an outline).
TEST(RendererTest, HullPaintIsItsArea) {
  const HullPaint white{cv::Scalar(255, 255, 255), cv::Scalar(255, 255, 255)};
  for (double angle : {0.0, 0.3, 1.1, 2.5}) {
    cv::Mat frame(64, 64, CV_8UC3, cv::Scalar(0, 0, 0));
    draw_hull(frame, {31.7, 32.2}, angle, 22.0, 10.0, std::nullopt, white);
    EXPECT_NEAR(cv::sum(frame)[0] / 255.0, 185.9, 1.0) << "angle " << angle;
  }
}

// Tests that the truth coverage follows the crossing geometry: blocked while |y| <= r, i.e. 2r/16 of the run.
TEST(RendererTest, TruthFollowsGeometry) {
  RenderOptions o;
  o.truth_radii_m = {1.5, 4.0};
  TruthTable truth;
  ASSERT_TRUE(compute_truth(testing::crossing_recording(), o, truth).ok());
  ASSERT_EQ(truth.frames.size(), 161u);
  const double frame_share = 1.0 / 161.0;
  EXPECT_NEAR(truth.coverage(0), 3.0 / 16.0, 1.5 * frame_share);
  EXPECT_NEAR(truth.coverage(1), 0.5, 1.5 * frame_share);
}

// Tests that the truth's pixel positions follow the camera: east is +x, north is -y, px_per_m apart.
TEST(RendererTest, TruthPixelsUseTheScale) {
  RenderOptions o;
  o.px_per_m = 25.0;
  TruthTable truth;
  ASSERT_TRUE(compute_truth(testing::crossing_recording(), o, truth).ok());
  const auto vip = truth.frames[0].vehicle_px[0];
  const auto photographer = truth.frames[0].vehicle_px[1];
  const auto cross_late = truth.frames.back().vehicle_px[2];
  const auto cross_early = truth.frames.front().vehicle_px[2];
  EXPECT_NEAR(photographer->x - vip->x, 12.0 * 25.0, 1e-6);
  EXPECT_NEAR(photographer->y - vip->y, 0.0, 1e-6);
  EXPECT_LT(cross_late->y, cross_early->y);  // moving north = up the image
}

// Tests that a rendered video can be read back with the right frame count and size, with its truth file.
TEST(RendererTest, WritesReadableVideoAndTruth) {
  RenderOptions o;
  o.px_per_m = 10.0;
  o.noise = NoiseLevel::kFull;
  o.blur_px = 3;
  o.drift_px = 4;
  const std::string path = temp_path("small.avi");
  RenderSummary summary;
  ASSERT_TRUE(render_video(testing::crossing_recording(4.0), o, path, summary).ok());
  EXPECT_EQ(summary.frames, 41);
  cv::VideoCapture capture(path, cv::CAP_FFMPEG);
  ASSERT_TRUE(capture.isOpened());
  cv::Mat frame;
  int frames = 0;
  while (capture.read(frame)) {
    EXPECT_EQ(frame.cols, summary.width_px);
    EXPECT_EQ(frame.rows, summary.height_px);
    ++frames;
  }
  EXPECT_EQ(frames, 41);
  TruthTable truth;
  ASSERT_TRUE(read_truth(summary.truth_path, truth).ok());
  EXPECT_EQ(truth.frames.size(), 41u);
  EXPECT_EQ(truth.agents.at(2), "cross");
  EXPECT_EQ(truth.roles.at(1), Role::kPhotographer);
  EXPECT_EQ(truth.radii_m, (std::vector<double>{1.5, 3.0, 5.0}));
}

// Tests that an MP4 output works as well.
TEST(RendererTest, WritesMp4) {
  RenderOptions o;
  o.px_per_m = 8.0;
  const std::string path = temp_path("small.mp4");
  RenderSummary summary;
  ASSERT_TRUE(render_video(testing::crossing_recording(1.0), o, path, summary).ok());
  cv::VideoCapture capture(path, cv::CAP_FFMPEG);
  ASSERT_TRUE(capture.isOpened());
  cv::Mat frame;
  EXPECT_TRUE(capture.read(frame));
}

// Tests that an unsupported extension is refused naming the option.
TEST(RendererTest, RejectsUnsupportedExtension) {
  RenderSummary summary;
  const Status s =
      render_video(testing::crossing_recording(1.0), RenderOptions{}, temp_path("x.gif"), summary);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("--out: "), std::string::npos);
  EXPECT_NE(s.message().find("must end in .avi"), std::string::npos);
}

// Tests that bad option values are refused naming the option.
TEST(RendererTest, RejectsBadOptions) {
  RenderOptions o;
  o.fps = 0;
  RenderSummary summary;
  const Status s = render_video(testing::crossing_recording(1.0), o, temp_path("y.avi"), summary);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("--fps"), std::string::npos);
}

// Tests that a truth file round-trips through write_truth and read_truth, including absent vehicles.
TEST(RendererTest, TruthRoundTrip) {
  TruthTable t;
  t.radii_m = {1.5, 3};
  t.agents = {"a", "b"};
  t.roles = {Role::kVip, Role::kOther};
  t.frames.push_back(TruthFrame{0, 0.0, {true, false}, {Point2{1.5, 2.25}, std::nullopt}});
  const std::string path = temp_path("t.truth.csv");
  ASSERT_TRUE(write_truth(path, t).ok());
  TruthTable back;
  ASSERT_TRUE(read_truth(path, back).ok());
  ASSERT_EQ(back.frames.size(), 1u);
  EXPECT_EQ(back.frames[0].covered, (std::vector<bool>{true, false}));
  ASSERT_TRUE(back.frames[0].vehicle_px[0].has_value());
  EXPECT_DOUBLE_EQ(back.frames[0].vehicle_px[0]->y, 2.25);
  EXPECT_FALSE(back.frames[0].vehicle_px[1].has_value());
  EXPECT_EQ(back.roles[1], Role::kOther);
}

}  // namespace
}  // namespace flotilla::video
