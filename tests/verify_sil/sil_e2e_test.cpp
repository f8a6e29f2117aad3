// End-to-end: `flotilla sil` runs real flotillad processes for a scenario, records, plots, and leaves no
// orphans.
#include <dirent.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "tests/support/test_files.h"
#include "tests/verify_sil/outcome_header.h"
namespace {

using flotilla::testing::file_text;
using flotilla::testing::make_temp_dir;
using flotilla::testing::run_shell;

// A small 3-vehicle scenario so the test runs in a few seconds.
std::string write_scenario(const std::string& dir, double duration_s) {
  const std::string path = dir + "/mini.conf";
  std::ofstream(path) << "mission.duration_s = " << duration_s << "\nmission.time_scale = 50\n"
                      << "defaults.sim.model = boat\ndefaults.log.level = warn\n"
                      << "vehicle.a.sim.start = 0,0\nvehicle.a.algorithm = hold\n"
                      << "vehicle.b.sim.start = 5,0\nvehicle.b.algorithm = waypoints\n"
                      << "vehicle.b.algorithm.args.points = 20,0;20,20\n"
                      << "vehicle.c.sim.model = quadcopter\nvehicle.c.algorithm = waypoints\n"
                      << "vehicle.c.algorithm.args.points = -10,10\n";
  return path;
}

// Process ids of running flotillad processes whose command line mentions `needle`.
std::vector<pid_t> flotillad_with(const std::string& needle) {
  std::vector<pid_t> pids;
  DIR* d = opendir("/proc");
  while (dirent* e = readdir(d)) {
    const pid_t pid = atoi(e->d_name);
    if (pid <= 0) continue;
    // A process that exits while it is read (another test's daemons stopping) makes the read fail with ESRCH,
    // which the stream reports by throwing: it is not running, so skip it.
    try {
      std::ifstream f(std::string("/proc/") + e->d_name + "/cmdline");
      std::string cmd((std::istreambuf_iterator<char>(f)), {});
      if (cmd.find("flotillad") != std::string::npos && cmd.find(needle) != std::string::npos) {
        std::ifstream st(std::string("/proc/") + e->d_name + "/stat");
        std::string stat((std::istreambuf_iterator<char>(st)), {});
        if (stat.find(") Z") == std::string::npos) pids.push_back(pid);  // zombies are already dead
      }
    } catch (const std::ios_base::failure&) {
    }
  }
  closedir(d);
  return pids;
}

// Tests that the demo scenario's 6 daemons exchange positions, the recording exists and the plot is written.
TEST(SilE2E, DemoScenarioRunsSixGossipingDaemons) {
  const std::string dir = make_temp_dir("sil");
  int code = 0;
  const std::string out = run_shell(std::string(FLOTILLA_PATH) + " sil " + FLOTILLA_SOURCE_DIR +
                                        "/scenarios/demo-hold-waypoints.conf" +
                                        " --set mission.duration_s=60 --out " + dir + "/demo",
                                    &code);
  ASSERT_EQ(code, 0) << out;
  EXPECT_NE(out.find("status=ok"), std::string::npos) << out;
  EXPECT_EQ(out.find(" NO\n"), std::string::npos) << "a vehicle lacked another's location:\n" << out;
  int yes = 0;
  for (size_t at = out.find(" yes\n"); at != std::string::npos; at = out.find(" yes\n", at + 1)) ++yes;
  EXPECT_EQ(yes, 6) << out;
  std::ifstream poses(dir + "/demo/poses.csv");
  std::string header;
  std::getline(poses, header);
  EXPECT_EQ(header,
            "t_s,agent,role,true_x_m,true_y_m,true_heading_rad,est_x_m,est_y_m,est_heading_rad,speed_mps");
  size_t rows = 0;
  for (std::string line; std::getline(poses, line);) ++rows;
  EXPECT_GE(rows, 6u * 600u);  // 6 vehicles x 60 s x 10 Hz: lockstep skips no tick
  // Every delta sent and received: applied ones and stale copies (the periodic resyncs repeat versions).
  std::ifstream deltas(dir + "/demo/base1/deltas.csv");
  std::map<std::string, size_t> directions;
  std::getline(deltas, header);
  EXPECT_EQ(header, "t_s,direction,key,clock,writer,value");
  for (std::string line; std::getline(deltas, line);) {
    const size_t a = line.find(',');
    ++directions[line.substr(a + 1, line.find(',', a + 1) - a - 1)];
  }
  EXPECT_GT(directions["sent"], 0u);
  EXPECT_GT(directions["applied"], 0u);
  EXPECT_GT(directions["stale"], 0u);
  EXPECT_EQ(directions.size(), 3u);
  struct stat st {};

  const std::string plot = run_shell(std::string(FLOTILLA_PATH) + " plot " + dir + "/demo", &code);
  ASSERT_EQ(code, 0) << plot;
  EXPECT_NE(plot.find("plot=" + dir + "/demo/mission.svg\nplot=" + dir + "/demo/mission.png"),
            std::string::npos)
      << plot;
  ASSERT_EQ(stat((dir + "/demo/mission.png").c_str(), &st), 0);
  EXPECT_GT(st.st_size, 10000);
  EXPECT_TRUE(file_text(dir + "/demo/mission.svg").starts_with("<?xml"));
  EXPECT_FALSE(std::ifstream(dir + "/demo/outcome.csv")) << "the demo has no vip and photographer to score";
}

// Tests that a failing mission leaves outcome.csv (what, when, between whom) beside poses.csv, and that
// `flotilla plot --out` writes the figure marking it as SVG and PNG.
TEST(SilE2E, FailingMissionWritesItsOutcomeForThePlot) {
  const std::string dir = make_temp_dir("sil");
  int code = 0;
  // tiny-guard with the guard far away: the photographer gets its picture after exposure_s (2 s).
  const std::string out =
      run_shell(std::string(FLOTILLA_PATH) + " sil " + FLOTILLA_SOURCE_DIR +
                    "/tests/verify_campaign/tiny-guard.conf --set vehicle.guard.sim.start=40,0" +
                    " --set vehicle.cam.sim.start=10,0 --out " + dir + "/run",
                &code);
  ASSERT_EQ(code, 0) << out;
  ASSERT_NE(out.find("failure=picture at_s="), std::string::npos) << out;
  std::ifstream outcome(dir + "/run/outcome.csv");
  std::string header, row;
  std::getline(outcome, header);
  std::getline(outcome, row);
  EXPECT_EQ(header, flotilla::verify::testing::kDocumentedOutcomeHeader);
  EXPECT_TRUE(row.starts_with("failure,picture,2")) << row;
  EXPECT_NE(row.find(",cam+vip,"), std::string::npos) << row;
  EXPECT_TRUE(row.ends_with(",3,30,1,2")) << row;  // protect radius 3 m, camera range 30 m, ..., exposure 2 s
  const std::string plot = run_shell(
      std::string(FLOTILLA_PATH) + " plot " + dir + "/run --out " + dir + "/fig.png --title tiny", &code);
  ASSERT_EQ(code, 0) << plot;
  const std::string svg = file_text(dir + "/fig.svg");
  EXPECT_TRUE(svg.starts_with("<?xml")) << svg.substr(0, 80);
  EXPECT_NE(svg.find("picture at 2"), std::string::npos) << "the failure is not marked";
  EXPECT_NE(svg.find("guard (protector)"), std::string::npos);
  struct stat st {};
  ASSERT_EQ(stat((dir + "/fig.png").c_str(), &st), 0);
  EXPECT_GT(st.st_size, 10000);
}

// Tests that a scenario error is reported with file, line and key, exit code 2, and nothing starts.
TEST(SilE2E, BadScenarioExitsTwo) {
  const std::string dir = make_temp_dir("sil");
  std::ofstream(dir + "/bad.conf") << "vehicle.a.loop.hz = 0\n";
  int code = 0;
  const std::string out =
      run_shell(std::string(FLOTILLA_PATH) + " sil " + dir + "/bad.conf --out " + dir + "/o", &code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find(dir + "/bad.conf:1: vehicle.a.loop.hz"), std::string::npos) << out;
}

// Tests that killing the launcher with SIGKILL takes every child daemon with it (no orphans).
TEST(SilE2E, SigkillOfLauncherLeavesNoOrphans) {
  const std::string dir = make_temp_dir("sil");
  const std::string scenario = write_scenario(dir, 3600);
  const std::string out = dir + "/orphans";
  pid_t launcher = fork();
  if (launcher == 0) {
    freopen("/dev/null", "w", stdout);
    execl(FLOTILLA_PATH, FLOTILLA_PATH, "sil", scenario.c_str(), "--out", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the three daemons run.
  for (int i = 0; i < 200 && flotillad_with(out).size() < 3; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_EQ(flotillad_with(out).size(), 3u);
  kill(launcher, SIGKILL);
  waitpid(launcher, nullptr, 0);
  size_t left = 3;
  for (int i = 0; i < 100 && left > 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    left = flotillad_with(out).size();
  }
  EXPECT_EQ(left, 0u) << "daemons outlived the launcher";
}

// Tests that a mission whose vehicle is killed with SIGKILL part-way is reported as an error, never scored as
// a success or failure from the part that ran: outcome=error, status=error, exit 1 (issue 15, defect 19).
TEST(SilE2E, SigkillOfAVehicleIsAnErrorNotAnOutcome) {
  const std::string dir = make_temp_dir("sil");
  const std::string scenario = std::string(FLOTILLA_SOURCE_DIR) + "/scenarios/boats/tight-short.conf";
  const std::string out = dir + "/cut";
  const std::string summary = dir + "/stdout.txt";
  pid_t launcher = fork();
  if (launcher == 0) {
    freopen(summary.c_str(), "w", stdout);
    execl(FLOTILLA_PATH, FLOTILLA_PATH, "sil", scenario.c_str(), "--set", "mission.duration_s=3600", "--out",
          out.c_str(), "--no-record", static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 300 && flotillad_with(out).size() < 6; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_EQ(flotillad_with(out).size(), 6u);
  // Long enough for the monitor to hold truth samples a score could be drawn from (the photographer starts
  // 25-45 m out: the first part of the mission scores a success).
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const std::vector<pid_t> photographer = flotillad_with(out + "/photographer/");
  ASSERT_EQ(photographer.size(), 1u);
  kill(photographer[0], SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(launcher, &status, 0), launcher);
  std::ifstream f(summary);
  const std::string text((std::istreambuf_iterator<char>(f)), {});
  ASSERT_TRUE(WIFEXITED(status)) << text;
  EXPECT_EQ(WEXITSTATUS(status), 1) << text;
  EXPECT_EQ(text.find("outcome=success"), std::string::npos) << text;
  EXPECT_EQ(text.find("outcome=failure"), std::string::npos) << text;
  EXPECT_NE(text.find("\noutcome=error\n"), std::string::npos) << text;
  EXPECT_NE(text.find("status=error (vehicle photographer exited with code 137"), std::string::npos) << text;
  EXPECT_EQ(text.find("digest="), std::string::npos) << text;
}

}  // namespace

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

// Tests that a mission's true trajectory does not depend on the time scale (virtual time drives everything).
TEST(SilE2E, SameSeedSameTrajectoryAtAnyTimeScale) {
  const std::string dir = make_temp_dir("sil");
  std::ofstream(dir + "/one.conf")
      << "mission.duration_s = 8\ndefaults.log.level = warn\n"
      << "vehicle.a.sim.start = 0,0\nvehicle.a.sim.seed = 5\n"
      << "vehicle.a.algorithm = waypoints\nvehicle.a.algorithm.args.points = 10,5\n";
  std::map<double, std::pair<double, double>> runs[2];
  const double scales[2] = {1, 50};
  for (int i = 0; i < 2; ++i) {
    int code = 0;
    const std::string o = dir + "/s" + std::to_string(i);
    const std::string out =
        run_shell(std::string(FLOTILLA_PATH) + " sil " + dir +
                      "/one.conf --set mission.time_scale=" + std::to_string(scales[i]) + " --out " + o,
                  &code);
    ASSERT_EQ(code, 0) << out;
    std::ifstream poses(o + "/poses.csv");
    std::string line;
    std::getline(poses, line);
    while (std::getline(poses, line)) {
      const auto f = split(line);
      runs[i][std::stod(f[0])] = {std::stod(f[3]), std::stod(f[4])};
    }
  }
  size_t compared = 0;
  double worst = 0;
  for (const auto& [t, p] : runs[0]) {
    auto it = runs[1].find(t);
    if (it == runs[1].end() || t > 7.5) continue;
    worst = std::max(worst, std::hypot(p.first - it->second.first, p.second - it->second.second));
    ++compared;
  }
  EXPECT_GT(compared, 60u);
  EXPECT_LT(worst, 0.05) << "true positions differ by up to " << worst << " m";
}

// The value of "name=" at the start of a line of `out` (empty when absent); values end at a space or newline.
std::string field(const std::string& out, const std::string& name) {
  size_t at = out.rfind(name + "=", 0) == 0 ? 0 : out.find("\n" + name + "=");
  if (at == std::string::npos) at = out.find(" " + name + "=");
  if (at == std::string::npos) return "";
  const size_t begin = out.find('=', at) + 1;
  return out.substr(begin, out.find_first_of(" \n", begin) - begin);
}

// Tests that one trial of a Paparazzi scenario, run twice with `flotilla sil --trial K --seed S`, gives
// byte-identical recordings (merged poses, every vehicle's poses and knowledge deltas) and the same digest.
TEST(SilE2E, SameTrialRepeatsByteForByte) {
  const std::string dir = make_temp_dir("sil");
  const std::string scenario = std::string(FLOTILLA_SOURCE_DIR) + "/scenarios/boats/tight-short.conf";
  std::string outs[2];
  for (int i = 0; i < 2; ++i) {
    int code = 0;
    outs[i] = run_shell(std::string(FLOTILLA_PATH) + " sil " + scenario +
                            " --trial 4 --seed 9 --set mission.duration_s=60 --out " + dir + "/r" +
                            std::to_string(i),
                        &code);
    ASSERT_EQ(code, 0) << outs[i];
  }
  EXPECT_EQ(field(outs[0], "digest").size(), 32u) << outs[0];
  EXPECT_EQ(field(outs[0], "digest"), field(outs[1], "digest"));
  EXPECT_EQ(field(outs[0], "outcome"), field(outs[1], "outcome"));
  const std::string merged = file_text(dir + "/r0/poses.csv");
  EXPECT_GT(merged.size(), 100000u);
  EXPECT_TRUE(merged == file_text(dir + "/r1/poses.csv")) << "merged poses.csv differ";
  for (const char* v : {"vip", "photographer", "p1", "p2", "p3", "p4"}) {
    for (const char* f : {"poses.csv", "deltas.csv"}) {
      const std::string a = file_text(dir + "/r0/" + v + "/" + f);
      EXPECT_FALSE(a.empty()) << v << "/" << f;
      EXPECT_TRUE(a == file_text(dir + "/r1/" + v + "/" + f)) << v << "/" << f << " differ";
    }
  }
}

}  // namespace
