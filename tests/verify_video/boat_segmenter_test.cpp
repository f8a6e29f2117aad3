#include "verify/video/boat_segmenter.h"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "verify/video/boat_painter.h"
#include "verify/video/water_texture.h"

namespace flotilla::video {
namespace {

constexpr double kLengthPx = 22.0;
constexpr double kBeamPx = 10.0;

cv::Mat water_frame(int width = 320, int height = 240) {
  cv::Mat frame;
  WaterTexture(width, height, /* seed = */ 3, /* amplitude = */ 16.0, /* feature_px = */ 40.0)
      .paint(frame, 0.0);
  return frame;
}

// Tests that one boat gives one blob with a sub-pixel centroid and its true length.
TEST(BoatSegmenterTest, FindsOneBoat) {
  cv::Mat frame = water_frame();
  draw_hull(frame, {100.3, 120.7}, 0.4, kLengthPx, kBeamPx);
  BoatSegmenter seg;
  const auto blobs = seg.segment(frame);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_NEAR(blobs[0].centroid_px.x, 100.3, 0.5);
  EXPECT_NEAR(blobs[0].centroid_px.y, 120.7, 0.5);
  EXPECT_NEAR(blobs[0].long_axis_px, kLengthPx, 1.5);
  EXPECT_FALSE(blobs[0].touches_border);
}

// Tests that two boats touching side by side come out as one blob of about twice a boat's area.
TEST(BoatSegmenterTest, TouchingBoatsMerge) {
  cv::Mat single = water_frame();
  draw_hull(single, {160, 120}, 0.0, kLengthPx, kBeamPx);
  BoatSegmenter seg;
  const auto one = seg.segment(single);
  ASSERT_EQ(one.size(), 1u);
  cv::Mat frame = water_frame();
  draw_hull(frame, {160, 115.5}, 0.0, kLengthPx, kBeamPx);
  draw_hull(frame, {160, 124.5}, 0.0, kLengthPx, kBeamPx);
  const auto blobs = seg.segment(frame);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_NEAR(blobs[0].area_px / one[0].area_px, 2.0, 0.3);
}

// Tests that a boat half out of the image is flagged as cut by the border, and one fully out is not found.
TEST(BoatSegmenterTest, BoatLeavingTheFrame) {
  cv::Mat frame = water_frame();
  draw_hull(frame, {4.0, 100.0}, 0.0, kLengthPx, kBeamPx);
  BoatSegmenter seg;
  const auto leaving = seg.segment(frame);
  ASSERT_EQ(leaving.size(), 1u);
  EXPECT_TRUE(leaving[0].touches_border);
  cv::Mat gone = water_frame();
  draw_hull(gone, {-30.0, 100.0}, 0.0, kLengthPx, kBeamPx);
  EXPECT_TRUE(seg.segment(gone).empty());
}

// Tests that a bright glare blob of boat size and shape is rejected while the boat beside it is kept.
TEST(BoatSegmenterTest, RejectsBoatSizedGlare) {
  cv::Mat frame = water_frame();
  cv::ellipse(frame, cv::Point(200, 80), cv::Size(11, 5), 30.0, 0, 360, cv::Scalar(250, 250, 255), cv::FILLED,
              cv::LINE_AA);
  draw_hull(frame, {80, 160}, 1.0, kLengthPx, kBeamPx);
  BoatSegmenter seg;
  const auto blobs = seg.segment(frame);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_NEAR(blobs[0].centroid_px.x, 80.0, 1.0);
  EXPECT_NEAR(blobs[0].centroid_px.y, 160.0, 1.0);
}

// Tests that dark specks below the minimum area are not boats.
TEST(BoatSegmenterTest, RejectsSpeck) {
  cv::Mat frame = water_frame();
  cv::rectangle(frame, cv::Rect(50, 50, 2, 2), cv::Scalar(30, 30, 30), cv::FILLED);
  BoatSegmenter seg;
  EXPECT_TRUE(seg.segment(frame).empty());
}

// Tests that once the boat area is known, a dark region far larger than a few boats is rejected.
TEST(BoatSegmenterTest, RejectsOversizedDarkRegion) {
  cv::Mat frame = water_frame();
  cv::rectangle(frame, cv::Rect(150, 60, 60, 50), cv::Scalar(40, 40, 40), cv::FILLED);
  draw_hull(frame, {60, 180}, 0.0, kLengthPx, kBeamPx);
  BoatSegmenter seg;
  ASSERT_EQ(seg.segment(frame).size(), 2u);
  seg.set_expected_boat_area_px(kLengthPx * kBeamPx * 0.85);
  const auto blobs = seg.segment(frame);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_NEAR(blobs[0].centroid_px.x, 60.0, 1.0);
}

// Tests that a hull lighter than the water is found once learned from its label, at its size, while the
// dark default would not see it; its wake-like foam streak and a shadow beside it stay out of the blob.
TEST(BoatSegmenterTest, LearnsALightHull) {
  cv::Mat frame = water_frame();
  const HullPaint light = HullPaint::of(cv::Scalar(232, 236, 238));
  draw_shadow(frame, {150.0, 110.0}, 0.3, kLengthPx, kBeamPx, {3.3, 3.3}, 0.25);
  cv::line(frame, cv::Point(130, 104), cv::Point(100, 95), cv::Scalar(190, 175, 150), 5, cv::LINE_AA);
  draw_hull(frame, {150.0, 110.0}, 0.3, kLengthPx, kBeamPx, std::nullopt, light);
  BoatSegmenter seg;
  EXPECT_TRUE(seg.segment(frame).empty());  // not darker than the water
  ASSERT_TRUE(seg.learn(frame, {{150.0, 110.0}}));
  const auto blobs = seg.segment(frame);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_NEAR(blobs[0].centroid_px.x, 150.0, 0.6);
  EXPECT_NEAR(blobs[0].centroid_px.y, 110.0, 0.6);
  EXPECT_NEAR(blobs[0].long_axis_px, kLengthPx, 1.5);
}

// Tests that a coloured hull (orange, about as bright as the water) is learned and found at its size, and
// that a white glint beside it is not taken for it.
TEST(BoatSegmenterTest, LearnsAColouredHull) {
  cv::Mat frame = water_frame();
  draw_hull(frame, {90.0, 140.0}, 2.0, kLengthPx, kBeamPx, std::nullopt,
            HullPaint::of(cv::Scalar(40, 90, 220)));
  cv::ellipse(frame, cv::Point(230, 60), cv::Size(11, 5), 30.0, 0, 360, cv::Scalar(250, 250, 255), cv::FILLED,
              cv::LINE_AA);
  BoatSegmenter seg;
  ASSERT_TRUE(seg.learn(frame, {{90.0, 140.0}}));
  const auto blobs = seg.segment(frame);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_NEAR(blobs[0].centroid_px.x, 90.0, 0.6);
  EXPECT_NEAR(blobs[0].centroid_px.y, 140.0, 0.6);
  EXPECT_NEAR(blobs[0].long_axis_px, kLengthPx, 1.5);
}

// Tests that learning fails, keeping the default, where nothing differs from the water near the points.
TEST(BoatSegmenterTest, LearningOnOpenWaterFails) {
  BoatSegmenter seg;
  EXPECT_FALSE(seg.learn(water_frame(), {{100.0, 100.0}}));
  EXPECT_EQ(seg.appearance().colours.size(), HullAppearance::dark_default().colours.size());
}

// Tests that open water yields no blobs.
TEST(BoatSegmenterTest, OpenWaterHasNoBlobs) {
  BoatSegmenter seg;
  EXPECT_TRUE(seg.segment(water_frame()).empty());
}

}  // namespace
}  // namespace flotilla::video
