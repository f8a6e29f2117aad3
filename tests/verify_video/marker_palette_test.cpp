#include "verify/video/marker_palette.h"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "verify/video/boat_painter.h"
#include "verify/video/water_texture.h"

namespace flotilla::video {
namespace {

double hue_gap_deg(double a, double b) {
  const double d = std::fabs(a - b);
  return std::min(d, 360.0 - d);
}

// Tests that every marker colour is as dark as the hull's cabin (so segmentation is unchanged), far from the
// water's hue and from every other marker's hue.
TEST(MarkerPaletteTest, ColoursAreDarkAndDistinct) {
  const auto& palette = marker_palette();
  ASSERT_EQ(palette.size(), 8u);
  const cv::Scalar w = WaterTexture::default_bgr();
  double water_chroma = 0.0;
  const double water_hue =
      hue_deg(static_cast<int>(w[0]), static_cast<int>(w[1]), static_cast<int>(w[2]), water_chroma);
  for (size_t i = 0; i < palette.size(); ++i) {
    const cv::Scalar& c = palette[i].bgr;
    EXPECT_LE(std::max({c[0], c[1], c[2]}), 80.0) << palette[i].name;
    double chroma = 0.0;
    const double h = hue_deg(static_cast<int>(c[0]), static_cast<int>(c[1]), static_cast<int>(c[2]), chroma);
    EXPECT_NEAR(hue_gap_deg(h, palette[i].hue_deg), 0.0, 1.0) << palette[i].name;
    EXPECT_GE(chroma, 75.0) << palette[i].name;
    EXPECT_GE(hue_gap_deg(h, water_hue), 45.0) << palette[i].name;
    for (size_t j = 0; j < i; ++j) {
      EXPECT_GE(hue_gap_deg(palette[i].hue_deg, palette[j].hue_deg), 30.0)
          << palette[i].name << " vs " << palette[j].name;
    }
  }
}

// Tests that a table is parsed in order and formats back to the same text.
TEST(MarkerPaletteTest, ParsesTable) {
  std::vector<MarkerEntry> table;
  ASSERT_TRUE(parse_marker_table("vip=violet, p1=red,photographer=orange", table).ok());
  ASSERT_EQ(table.size(), 3u);
  EXPECT_EQ(table[0].label, "vip");
  EXPECT_EQ(table[0].colour, *find_marker_colour("violet"));
  EXPECT_EQ(format_marker_table(table), "vip=violet,p1=red,photographer=orange");
}

// Tests that bad tables are refused with a message naming the bad item.
TEST(MarkerPaletteTest, RejectsBadTables) {
  std::vector<MarkerEntry> table;
  EXPECT_EQ(parse_marker_table("", table).message(), "--markers: empty table (give name=colour,...)");
  EXPECT_EQ(parse_marker_table("vip", table).message(), "--markers: 'vip' must be name=colour");
  EXPECT_EQ(parse_marker_table("=red", table).message(), "--markers: '=red' has no name");
  EXPECT_EQ(parse_marker_table("vip=blue", table).message(),
            "--markers: colour 'blue' is not one of red, yellow, green, magenta, orange, violet, teal, pink");
  EXPECT_EQ(parse_marker_table("vip=red,vip=green", table).message(), "--markers: 'vip' given twice");
  EXPECT_EQ(parse_marker_table("vip=red,p1=red", table).message(), "--markers: colour 'red' given twice");
}

// Tests that the default table gives label k colour k, and labels beyond the palette none.
TEST(MarkerPaletteTest, DefaultTableFollowsLabelOrder) {
  std::vector<std::string> names;
  for (int i = 0; i < 10; ++i) names.push_back("b" + std::to_string(i));
  const auto table = default_marker_table(names);
  ASSERT_EQ(table.size(), marker_palette().size());
  for (size_t k = 0; k < table.size(); ++k) {
    EXPECT_EQ(table[k].label, names[k]);
    EXPECT_EQ(table[k].colour, k);
  }
}

// Tests that all eight marked hulls, JPEG-compressed as in an MJPG video, are found with their own colour at
// their centre.
TEST(MarkerPaletteTest, FindsEveryMarkerAfterJpeg) {
  const WaterTexture water(400, 200, 3, 16.0, 40.0);
  cv::Mat frame;
  water.paint(frame, 0.0);
  std::vector<Point2> centres;
  for (size_t k = 0; k < marker_palette().size(); ++k) {
    centres.push_back({40.0 + 45.0 * static_cast<double>(k % 4) + 0.3 * k, 60.0 + 80.0 * (k / 4)});
    draw_hull(frame, centres.back(), 0.4 * static_cast<double>(k), 22.0, 10.0, marker_palette()[k].bgr);
  }
  std::vector<uint8_t> jpeg;
  ASSERT_TRUE(cv::imencode(".jpg", frame, jpeg, {cv::IMWRITE_JPEG_QUALITY, 75}));
  frame = cv::imdecode(jpeg, cv::IMREAD_COLOR);
  BoatSegmenter segmenter;
  const std::vector<Blob> blobs = segmenter.segment(frame);
  ASSERT_EQ(blobs.size(), centres.size());
  std::vector<std::string> names;
  for (size_t k = 0; k < centres.size(); ++k) names.push_back("b" + std::to_string(k));
  const auto sightings = find_markers(frame, blobs, default_marker_table(names));
  ASSERT_EQ(sightings.size(), centres.size());
  for (const MarkerSighting& s : sightings) {
    const Point2 c = centres[s.entry];
    EXPECT_LT(std::hypot(s.position_px.x - c.x, s.position_px.y - c.y), 1.5) << names[s.entry];
    const Blob& b = blobs[s.blob];
    EXPECT_LT(std::hypot(b.centroid_px.x - c.x, b.centroid_px.y - c.y), 1.5) << names[s.entry];
  }
}

// Tests that plain hulls and open water give no sightings (grey is not a colour).
TEST(MarkerPaletteTest, PlainHullsHaveNoMarkers) {
  const WaterTexture water(200, 120, 4, 28.0, 40.0);
  cv::Mat frame;
  water.paint(frame, 0.0);
  draw_hull(frame, {60, 60}, 0.3, 22.0, 10.0);
  draw_hull(frame, {140, 50}, 2.0, 22.0, 10.0);
  BoatSegmenter segmenter;
  const std::vector<Blob> blobs = segmenter.segment(frame);
  ASSERT_EQ(blobs.size(), 2u);
  EXPECT_TRUE(find_markers(frame, blobs, default_marker_table({"a", "b", "c"})).empty());
}

}  // namespace
}  // namespace flotilla::video
