#include "verify/video/scale_estimator.h"

#include <gtest/gtest.h>

namespace flotilla::video {
namespace {

// Tests that no measurements give no scale.
TEST(ScaleEstimatorTest, EmptyGivesNothing) {
  ScaleEstimator s;
  EXPECT_FALSE(s.long_axis_px().has_value());
  EXPECT_FALSE(s.px_per_m(1.1).has_value());
}

// Tests that quantised measurements (22 or 23 px) average to the sub-pixel value instead of flipping.
TEST(ScaleEstimatorTest, AveragesQuantisation) {
  ScaleEstimator s;
  for (int i = 0; i < 100; ++i) s.add_long_axis_px(i % 4 == 0 ? 23.0 : 22.0);  // true length 22.25
  ASSERT_TRUE(s.long_axis_px().has_value());
  EXPECT_NEAR(*s.long_axis_px(), 22.25, 0.1);
  EXPECT_NEAR(*s.px_per_m(1.1), 22.25 / 1.1, 0.1);
}

// Tests that a minority of outliers (merged or clipped blobs) does not move the estimate.
TEST(ScaleEstimatorTest, IgnoresOutliers) {
  ScaleEstimator s;
  for (int i = 0; i < 80; ++i) s.add_long_axis_px(20.0);
  for (int i = 0; i < 10; ++i) s.add_long_axis_px(60.0);
  for (int i = 0; i < 10; ++i) s.add_long_axis_px(3.0);
  EXPECT_DOUBLE_EQ(*s.long_axis_px(), 20.0);
}

// Tests that memory stays bounded while the estimate survives thinning; bad values are ignored.
TEST(ScaleEstimatorTest, BoundedMemory) {
  ScaleEstimator s(/* max_samples = */ 64);
  for (int i = 0; i < 10000; ++i) s.add_long_axis_px(30.0 + (i % 2));
  s.add_long_axis_px(-1.0);
  EXPECT_LE(s.count(), 64u);
  EXPECT_NEAR(*s.long_axis_px(), 30.5, 0.5);
}

// Tests the distrust: lengths within a few per cent of each other are trusted; lengths of which a quarter
// lost a tip (as on the isoluminant red kayak through H.264, docs/VIDEO.md) are flagged, naming the remedy.
TEST(ScaleEstimatorTest, SaysWhenTheLengthsSpreadWidely) {
  ScaleEstimator tight;
  for (int i = 0; i < 1000; ++i) tight.add_long_axis_px(20.0 + 0.1 * (i % 7 - 3));
  EXPECT_EQ(tight.distrust(), "");
  EXPECT_LT(tight.spread().iqr_fraction, 0.03);
  EXPECT_DOUBLE_EQ(tight.spread().inlier_fraction, 1.0);
  ScaleEstimator lost_tips;
  for (int i = 0; i < 1000; ++i)
    lost_tips.add_long_axis_px(i % 4 == 0 ? 12.5 + 0.1 * (i % 9) : 16.0 + 0.1 * (i % 7));
  EXPECT_NEAR(lost_tips.spread().inlier_fraction, 0.75, 0.01);
  const std::string why = lost_tips.distrust();
  EXPECT_NE(why.find("75.0 % of them within 15 %"), std::string::npos) << why;
  EXPECT_NE(why.find("give --px-per-m"), std::string::npos) << why;
  EXPECT_EQ(ScaleEstimator().distrust(), "");  // nothing measured: nothing to distrust (no scale either)
}

}  // namespace
}  // namespace flotilla::video
