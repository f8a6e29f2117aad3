#include "verify/video/video_cli.h"

#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/verify_video/crossing_scenario.h"
#include "verify/video/truth_file.h"

namespace flotilla::video {
namespace {

// Tests that --help prints the commands to stdout and exits 0.
TEST(VideoCliTest, HelpGoesToStdout) {
  std::ostringstream out, err;
  EXPECT_EQ(run_video_command({"--help"}, out, err), 0);
  EXPECT_NE(out.str().find("render"), std::string::npos);
  EXPECT_NE(out.str().find("analyze"), std::string::npos);
  EXPECT_TRUE(err.str().empty());
  std::ostringstream out2, err2;
  EXPECT_EQ(run_video_command({"analyze", "--help"}, out2, err2), 0);
  EXPECT_NE(out2.str().find("--labels"), std::string::npos);
}

// Tests that misuse exits 2 with a message on stderr.
TEST(VideoCliTest, UsageErrorsExit2) {
  std::ostringstream out, err;
  EXPECT_EQ(run_video_command({"paint"}, out, err), 2);
  EXPECT_NE(err.str().find("unknown command 'paint'"), std::string::npos);
  std::ostringstream out2, err2;
  EXPECT_EQ(run_analyze({"v.avi", "--labels", "vip@1"}, out2, err2), 2);
  EXPECT_NE(err2.str().find("two numbers"), std::string::npos);
  std::ostringstream out3, err3;
  EXPECT_EQ(run_render({"dir", "--out", "x.avi", "--noise", "loud"}, out3, err3), 2);
  EXPECT_NE(err3.str().find("--noise: 'loud'"), std::string::npos);
  std::ostringstream out4, err4;
  EXPECT_EQ(run_render({"dir", "--bogus", "1"}, out4, err4), 2);
  EXPECT_NE(err4.str().find("unknown option --bogus"), std::string::npos);
}

// Tests that the look options (hull and water colours, shadows, vignetting, compression) and --labels-frame
// refuse bad values with one message naming the option.
TEST(VideoCliTest, BadLookOptionsExit2) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--hull", "pink"},
       "--hull: 'pink' is not a colour RRGGBB (six hex digits, e.g. eeece8) or one of dark, "
       "light, orange"},
      {{"--water", "12345g"}, "--water: '12345g' is not a colour RRGGBB"},
      {{"--shadows", "yes"}, "--shadows: 'yes' must be on or off"},
      {{"--vignette", "0.95"}, "--vignette: must be in 0..0.9"},
      {{"--jpeg-quality", "101"}, "--jpeg-quality: must be in 0..100"},
  };
  const auto dir = std::filesystem::temp_directory_path() / "flotilla_video_cli_look";
  std::filesystem::create_directories(dir);
  testing::write_poses_csv(dir.string(), testing::crossing_recording(1.0));
  for (const auto& [extra, message] : cases) {
    std::vector<std::string> args = {dir.string(), "--out", (dir / "x.avi").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    std::ostringstream out, err;
    const int code = run_render(args, out, err);
    EXPECT_NE(err.str().find(message), std::string::npos) << err.str();
    // Option values are checked before the recording is read (2) or when the render starts (1).
    EXPECT_TRUE(code == 2 || code == 1) << code;
  }
  std::ostringstream out, err;
  EXPECT_EQ(
      run_analyze({"v.avi", "--labels", "vip@1,1", "photographer@2,2", "--labels-frame", "-1"}, out, err), 2);
  EXPECT_NE(err.str().find("--labels-frame: must be >= 0"), std::string::npos) << err.str();
}

// Tests that a missing recording or video exits 1 with one clear error.
TEST(VideoCliTest, MissingFilesExit1) {
  std::ostringstream out, err;
  EXPECT_EQ(run_render({"/nonexistent", "--out", "/tmp/x.avi"}, out, err), 1);
  EXPECT_NE(err.str().find("/nonexistent/poses.csv: cannot open"), std::string::npos);
  std::ostringstream out2, err2;
  EXPECT_EQ(run_analyze({"/nonexistent.avi", "--labels", "vip@1,1", "photographer@2,2"}, out2, err2), 1);
  EXPECT_NE(err2.str().find("cannot open (missing or unreadable)"), std::string::npos);
}

// Tests render then analyze through the command-line entry points.
TEST(VideoCliTest, RenderThenAnalyze) {
  const auto dir = std::filesystem::temp_directory_path() / "flotilla_video_cli_test";
  std::filesystem::create_directories(dir);
  testing::write_poses_csv(dir.string(), testing::crossing_recording(3.0));
  const std::string video = (dir / "clip.avi").string();
  std::ostringstream out, err;
  ASSERT_EQ(run_render({dir.string(), "--out", video, "--px-per-m", "12", "--noise", "glint", "--seed", "4"},
                       out, err),
            0)
      << err.str();
  TruthTable truth;
  ASSERT_TRUE(read_truth(video + ".truth.csv", truth).ok());
  auto at = [&](size_t i) {
    return std::to_string(truth.frames[0].vehicle_px[i]->x) + "," +
           std::to_string(truth.frames[0].vehicle_px[i]->y);
  };
  std::ostringstream out2, err2;
  ASSERT_EQ(run_analyze({video, "--labels", "vip@" + at(0), "photographer@" + at(1), "cross@" + at(2),
                         "idle@" + at(3), "--radii", "4", "--out", (dir / "out").string()},
                        out2, err2),
            0)
      << err2.str();
  EXPECT_NE(out2.str().find("r=4m"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "coverage.csv"));
}

// Tests that render --markers id prints its colour table, that analyze reads that table back, and that bad
// marker options are usage errors naming the option.
TEST(VideoCliTest, MarkerTableRoundTrips) {
  const auto dir = std::filesystem::temp_directory_path() / "flotilla_video_cli_markers";
  std::filesystem::create_directories(dir);
  testing::write_poses_csv(dir.string(), testing::crossing_recording(2.0));
  const std::string video = (dir / "marked.avi").string();
  std::ostringstream out, err;
  ASSERT_EQ(run_render({dir.string(), "--out", video, "--noise", "none", "--markers", "id"}, out, err), 0)
      << err.str();
  const std::string table = "vip=red,photographer=yellow,cross=green,idle=magenta,stranger=orange";
  EXPECT_NE(out.str().find("markers: " + table + "\n"), std::string::npos) << out.str();
  TruthTable truth;
  ASSERT_TRUE(read_truth(video + ".truth.csv", truth).ok());
  auto at = [&](size_t i) {
    return std::to_string(truth.frames[0].vehicle_px[i]->x) + "," +
           std::to_string(truth.frames[0].vehicle_px[i]->y);
  };
  const std::vector<std::string> labels = {"--labels", "vip@" + at(0), "photographer@" + at(1),
                                           "cross@" + at(2), "idle@" + at(3)};
  std::vector<std::string> args = {video, "--out", (dir / "out").string(), "--markers",
                                   "vip=red,photographer=yellow,cross=green,idle=magenta"};
  args.insert(args.end(), labels.begin(), labels.end());
  std::ostringstream out2, err2;
  EXPECT_EQ(run_analyze(args, out2, err2), 0) << err2.str();
  args[4] = "vip=red,nobody=green";
  std::ostringstream out3, err3;
  EXPECT_EQ(run_analyze(args, out3, err3), 1);
  EXPECT_NE(err3.str().find("--markers: 'nobody' is not one of the --labels names"), std::string::npos)
      << err3.str();
  args[4] = "vip=blue";
  std::ostringstream out4, err4;
  EXPECT_EQ(run_analyze(args, out4, err4), 2);
  EXPECT_NE(err4.str().find("--markers: colour 'blue' is not one of"), std::string::npos) << err4.str();
  std::ostringstream out5, err5;
  EXPECT_EQ(run_render({dir.string(), "--out", video, "--markers", "role"}, out5, err5), 2);
  EXPECT_NE(err5.str().find("--markers: 'role' must be none or id"), std::string::npos) << err5.str();
}

}  // namespace
}  // namespace flotilla::video
