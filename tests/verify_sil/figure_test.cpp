// The figure pipeline without a mission: outcome.csv as flotilla sil writes it, and the mission figure that
// verify/plot/flotilla_figures.py draws from poses.csv and outcome.csv (SVG and PNG), with its error paths.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/test_files.h"
#include "tests/verify_sil/outcome_header.h"
#include "verify/sil/figure_script.h"
#include "verify/sil/outcome_file.h"
#include "verify/sil/trajectory_plot.h"

namespace flotilla::verify {
namespace {

namespace fs = std::filesystem;

using flotilla::testing::file_text;
using flotilla::testing::make_temp_dir;

// Expects BASE.svg (XML) and BASE.png (a PNG signature) to exist and hold a drawing.
void expect_svg_and_png(const std::string& base) {
  const std::string svg = file_text(base + ".svg");
  EXPECT_GT(svg.size(), 2000u) << base << ".svg";
  EXPECT_TRUE(svg.starts_with("<?xml") || svg.starts_with("<svg")) << svg.substr(0, 80);
  EXPECT_NE(svg.find("</svg>"), std::string::npos) << base << ".svg is not closed";
  const std::string png = file_text(base + ".png");
  EXPECT_GT(png.size(), 5000u) << base << ".png";
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << base << ".png is not a PNG";
}

// A recorded mission: a VIP going east, a photographer closing in from the north-east, two protectors.
void write_poses(const std::string& dir) {
  std::ofstream f(dir + "/poses.csv");
  f << "t_s,agent,role,true_x_m,true_y_m,true_heading_rad,est_x_m,est_y_m,est_heading_rad,speed_mps\n";
  for (int k = 0; k <= 600; ++k) {
    const double t = k / 10.0;
    f << t << ",cam,photographer," << 40 - 0.4 * t << "," << 30 - 0.3 * t << ",0,,,,1\n";
    f << t << ",p1,protector," << 0.5 * t + 3 << "," << 2 * std::sin(t / 10) << ",0,,,,1\n";
    f << t << ",p2,protector," << 0.5 * t - 3 << "," << -2 * std::sin(t / 10) << ",0,,,,1\n";
    f << t << ",vip,vip," << 0.5 * t << ",0,0,,,,0.5\n";
  }
}

algorithms::MissionOutcome picture_at_41() {
  algorithms::MissionOutcome m;
  m.failed = true;
  m.first_failure_s = m.first_exposure_failure_s = 41.3;
  m.longest_exposure_s = 2.0;
  m.min_separation_m = 2.5;
  return m;
}

const std::map<std::string, std::string> kRoles = {
    {"cam", "photographer"}, {"vip", "vip"}, {"p1", "protector"}, {"p2", "protector"}};

// Tests that outcome.csv has the documented header and names the failure, its time and the vehicles.
TEST(OutcomeFile, NamesTheFailureItsTimeAndVehicles) {
  const std::string dir = make_temp_dir("figure-outcome");
  algorithms::MissionOutcomeParams params;
  params.protector_radius_m = 1.5;
  ASSERT_TRUE(write_outcome_csv(dir, kRoles, params, picture_at_41()).ok());
  std::ifstream f(dir + "/outcome.csv");
  std::string header, row, extra;
  std::getline(f, header);
  std::getline(f, row);
  EXPECT_EQ(header, testing::kDocumentedOutcomeHeader);
  EXPECT_EQ(row, "failure,picture,41.3,cam+vip,41.3,,,2,2.5,1.5,30,1,2");
  EXPECT_FALSE(std::getline(f, extra));
}

// Tests that a collision names the pair that came first, and that no outcome removes a stale file.
TEST(OutcomeFile, CollisionNamesTheFirstPairAndNoOutcomeRemovesTheFile) {
  const std::string dir = make_temp_dir("figure-collision");
  algorithms::MissionOutcome m;
  m.failed = m.collision_failed = true;
  m.first_failure_s = m.first_collision_s = 7.7;
  m.collided_pairs = {{1, 3}, {1, 2}};  // scoring order: cam, vip, p1, p2
  ASSERT_TRUE(write_outcome_csv(dir, kRoles, {}, m).ok());
  std::ifstream f(dir + "/outcome.csv");
  std::string row;
  std::getline(f, row);
  std::getline(f, row);
  EXPECT_TRUE(row.starts_with("failure,collision,7.7,vip+p2,,7.7,vip+p2 vip+p1,")) << row;
  ASSERT_TRUE(write_outcome_csv(dir, kRoles, {}, std::nullopt).ok());
  EXPECT_FALSE(fs::exists(dir + "/outcome.csv"));
}

// Tests that the mission figure is written as SVG and PNG from poses.csv and outcome.csv.
TEST(MissionFigure, WritesSvgAndPngWithTheFailure) {
  const std::string dir = make_temp_dir("figure-mission");
  write_poses(dir);
  ASSERT_TRUE(write_outcome_csv(dir, kRoles, {}, picture_at_41()).ok());
  const Status s = plot_trajectories(dir, dir + "/mission.png", "a picture at 41.3 s");
  ASSERT_TRUE(s.ok()) << s.message();
  expect_svg_and_png(dir + "/mission");
  // The SVG keeps its text as text: the failure is marked and explained, the vehicles are in the legend.
  const std::string svg = file_text(dir + "/mission.svg");
  EXPECT_NE(svg.find("picture at 41.3 s: cam + vip"), std::string::npos);
  EXPECT_NE(svg.find("p2 (protector)"), std::string::npos);
  EXPECT_NE(svg.find("x east (m)"), std::string::npos);
}

// Tests that a recording without outcome.csv (no outcome roles, or an older recording) is drawn too.
TEST(MissionFigure, DrawsWithoutOutcome) {
  const std::string dir = make_temp_dir("figure-nooutcome");
  write_poses(dir);
  const Status s = plot_trajectories(dir, dir + "/plain", "");
  ASSERT_TRUE(s.ok()) << s.message();
  expect_svg_and_png(dir + "/plain");
}

// Tests that a row the script cannot read is reported with the file and line, and nothing is claimed.
TEST(MissionFigure, BadRowIsNamed) {
  const std::string dir = make_temp_dir("figure-badrow");
  write_poses(dir);
  std::ofstream(dir + "/poses.csv", std::ios::app) << "61,vip,vip,east,0,0,,,,0\n";
  const Status s = plot_trajectories(dir, dir + "/mission", "");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("poses.csv:2406: true_x_m: \"east\" is not a finite number"), std::string::npos)
      << s.message();
  // "nan" and "inf" read as floats in Python, but are no position either.
  for (const char* bad : {"nan", "inf"}) {
    write_poses(dir);
    std::ofstream(dir + "/poses.csv", std::ios::app) << "61,vip,vip," << bad << ",0,0,,,,0\n";
    const Status b = plot_trajectories(dir, dir + "/mission", "");
    ASSERT_FALSE(b.ok()) << bad;
    EXPECT_NE(
        b.message().find("poses.csv:2406: true_x_m: \"" + std::string(bad) + "\" is not a finite number"),
        std::string::npos)
        << b.message();
  }
}

// Tests that a missing recording is named before any script runs.
TEST(MissionFigure, MissingRecordingIsNamed) {
  const std::string dir = make_temp_dir("figure-missing");
  const Status s = plot_trajectories(dir, dir + "/mission", "");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(dir + "/poses.csv: cannot read"), std::string::npos) << s.message();
}

// Tests that a missing interpreter gives one line naming what to install.
TEST(FigureScript, MissingPythonNamesThePackage) {
  const std::string dir = make_temp_dir("figure-nopython");
  write_poses(dir);
  ::setenv("FLOTILLA_PYTHON", "/nonexistent/python3", 1);
  const Status s = plot_trajectories(dir, dir + "/mission", "");
  ::unsetenv("FLOTILLA_PYTHON");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("cannot run /nonexistent/python3"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("install python3-matplotlib"), std::string::npos) << s.message();
}

// Tests that an interpreter without matplotlib gives the same advice (python3 -S -I sees no dist-packages).
TEST(FigureScript, PythonWithoutMatplotlibNamesThePackage) {
  const std::string dir = make_temp_dir("figure-nompl");
  write_poses(dir);
  const std::string wrapper = dir + "/bare-python";
  std::ofstream(wrapper) << "#!/bin/sh\nexec /usr/bin/python3 -S -I \"$@\"\n";
  fs::permissions(wrapper, fs::perms::owner_all);
  ::setenv("FLOTILLA_PYTHON", wrapper.c_str(), 1);
  const Status s = plot_trajectories(dir, dir + "/mission", "");
  ::unsetenv("FLOTILLA_PYTHON");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("matplotlib is missing"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("install python3-matplotlib"), std::string::npos) << s.message();
}

// Tests that FLOTILLA_PLOT_SCRIPT overrides the script's path, and a wrong one is named.
TEST(FigureScript, ScriptPathOverride) {
  ::setenv("FLOTILLA_PLOT_SCRIPT", "/nonexistent/flotilla_figures.py", 1);
  EXPECT_EQ(figure_script_path(), "/nonexistent/flotilla_figures.py");
  const Status s = run_figure_script({"roc", "--data", "x.csv", "--out", "x"});
  ::unsetenv("FLOTILLA_PLOT_SCRIPT");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/nonexistent/flotilla_figures.py not found"), std::string::npos) << s.message();
  EXPECT_TRUE(figure_script_path().ends_with("verify/plot/flotilla_figures.py"));
}

// Tests that figure_base() drops one .png or .svg ending only.
TEST(FigureScript, FigureBaseDropsTheExtension) {
  EXPECT_EQ(figure_base("a/mission.png"), "a/mission");
  EXPECT_EQ(figure_base("a/mission.svg"), "a/mission");
  EXPECT_EQ(figure_base("a/mission"), "a/mission");
  EXPECT_EQ(figure_base("a/mission.pdf"), "a/mission.pdf");
}

}  // namespace
}  // namespace flotilla::verify
