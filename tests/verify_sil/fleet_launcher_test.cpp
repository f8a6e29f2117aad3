// The launcher (run_mission) with real flotillad processes: the start handshake, lockstep, the retry of a
// launch whose daemon lost its port, and that real failures (a daemon that cannot start, one that dies
// mid-mission) stay errors. Wrapper scripts stand in for flotillad where a failure must be provoked.
#include "verify/sil/fleet_launcher.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/test_files.h"

namespace flotilla::verify {
namespace {

using flotilla::testing::make_temp_dir;

// Three holding quadcopters, 20 simulated seconds: vip, photographer in range, a protector between them.
Scenario mini_scenario() {
  Scenario s;
  std::vector<std::string> errors;
  parse_scenario(
      "mission.duration_s = 20\nmission.time_scale = 100\nmission.domain = launchertest\n"
      "outcome.camera_range_m = 30\noutcome.protect_radius_m = 3\n"
      "defaults.sim.model = quadcopter\ndefaults.log.level = warn\ndefaults.algorithm = hold\n"
      "vehicle.vip.role = vip\nvehicle.vip.sim.start = 0,0\n"
      "vehicle.cam.role = photographer\nvehicle.cam.sim.start = 10,0\n"
      "vehicle.guard.role = protector\nvehicle.guard.sim.start = 3,0\n",
      "mini", s, errors);
  EXPECT_TRUE(errors.empty());
  return s;
}

std::vector<ResolvedVehicle> resolve(const Scenario& s) {
  std::vector<ResolvedVehicle> v;
  EXPECT_TRUE(resolve_vehicles(s, TrialInputs{1, 0, {}}, v).ok());
  return v;
}

// A wrapper around the real flotillad: `first` runs instead of it for the first vehicle started (the one
// that wins mkdir of a marker), every start appends a line to starts.txt.
std::string write_wrapper(const std::string& dir, const std::string& first) {
  const std::string path = dir + "/flotillad-wrapper";
  std::ofstream(path) << "#!/bin/sh\necho start >> " << dir << "/starts.txt\n"
                      << "if mkdir " << dir << "/first 2>/dev/null; then\n"
                      << first << "\nfi\nexec " << FLOTILLAD_PATH << " \"$@\"\n";
  ::chmod(path.c_str(), 0755);
  return path;
}

void cleanup(const std::string& dir) {
  std::error_code ec;  // best effort: a failed clean-up is not what these tests check
  std::filesystem::remove_all(dir, ec);
}

size_t line_count(const std::string& path) {
  std::ifstream f(path);
  size_t n = 0;
  for (std::string line; std::getline(f, line);) ++n;
  return n;
}

// Tests that every daemon starts at one epoch after all are initialised: each ran about all of its 200
// ticks (none joined late and skipped ahead), the monitor lost nothing, and the mission is scored.
TEST(FleetLauncher, StartHandshakeRunsEveryVehicleFromTimeZero) {
  const std::string dir = make_temp_dir("launcher");
  const Scenario s = mini_scenario();
  MissionResult r;
  ASSERT_TRUE(
      run_mission(s, resolve(s), LaunchOptions{FLOTILLAD_PATH, dir + "/m", false, 0, nullptr}, r).ok());
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_TRUE(r.outcome.has_value());
  EXPECT_FALSE(r.outcome->failed);  // the guard blocks the line of sight throughout
  ASSERT_EQ(r.vehicles.size(), 3u);
  for (const VehicleResult& v : r.vehicles) {
    EXPECT_TRUE(v.knows_everyone) << v.id;
    EXPECT_GE(v.ticks + v.overruns * 5, 190u) << v.id << ": started late or skipped most ticks";
  }
  cleanup(dir);
}

// Tests that ground truth reaches the monitor on its own channel and nowhere else: the mission is scored
// from every vehicle's truth samples, while no vehicle sent or received a `.truth` record, so an algorithm
// asking its knowledge base for another vehicle's truth (agent.vip.truth) gets nothing.
TEST(FleetLauncher, TruthReachesOnlyTheMonitor) {
  const std::string dir = make_temp_dir("launcher");
  const Scenario s = mini_scenario();
  MissionResult r;
  ASSERT_TRUE(
      run_mission(s, resolve(s), LaunchOptions{FLOTILLAD_PATH, dir + "/m", true, 0, nullptr}, r).ok());
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_TRUE(r.outcome.has_value());
  for (const char* id : {"vip", "cam", "guard"}) {
    // One sample per gossip send: 20 s at the default send.hz of 5, and the last words.
    EXPECT_GE(r.truth_samples[id], 95u) << id;
    const std::string deltas = flotilla::testing::file_text(dir + "/m/" + id + "/deltas.csv");
    ASSERT_NE(deltas.find("agent.vip.location"), std::string::npos) << id << ": gossip was recorded";
    EXPECT_EQ(deltas.find(".truth"), std::string::npos) << id << " sent or received truth";
  }
  cleanup(dir);
}

// Tests that a lock-stepped fleet at the highest time scale (faster than the machine) skips no tick and
// stops together at the gate: mission 20 s + 2 s margin at 10 Hz opens 221 ticks at most.
TEST(FleetLauncher, LockstepFleetSkipsNoTickAndStopsAtTheGate) {
  const std::string dir = make_temp_dir("launcher");
  Scenario s = mini_scenario();
  ASSERT_TRUE(s.lockstep);  // the default
  s.time_scale = 1000;
  MissionResult r;
  ASSERT_TRUE(
      run_mission(s, resolve(s), LaunchOptions{FLOTILLAD_PATH, dir + "/m", false, 0, nullptr}, r).ok());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GE(r.sim_seconds, 20.0);
  for (const VehicleResult& v : r.vehicles) {
    EXPECT_EQ(v.overruns, 0u) << v.id;
    // Stopped only once the whole fleet waited at the gate's last tick: (20 + 2 s margin) x 10 Hz + 1.
    EXPECT_EQ(v.ticks, 221u) << v.id;
  }
  cleanup(dir);
}

// The fleet.domain line of a generated daemon config.
std::string domain_of(const std::string& conf) {
  std::ifstream f(conf);
  for (std::string line; std::getline(f, line);) {
    if (line.rfind("fleet.domain = ", 0) == 0) return line.substr(15);
  }
  return "";
}

// Tests that every mission gossips in a domain of its own (the scenario's plus a suffix unique on the
// machine), so missions running at once ignore each other's datagrams as foreign.
TEST(FleetLauncher, EachMissionHasItsOwnFleetDomain) {
  const std::string dir = make_temp_dir("launcher");
  const Scenario s = mini_scenario();
  std::string domains[2];
  for (int i = 0; i < 2; ++i) {
    MissionResult r;
    const std::string m = dir + "/m" + std::to_string(i);
    ASSERT_TRUE(run_mission(s, resolve(s), LaunchOptions{FLOTILLAD_PATH, m, false, 0, nullptr}, r).ok());
    ASSERT_TRUE(r.ok) << r.error;
    domains[i] = domain_of(m + "/vip/flotillad.conf");
    EXPECT_EQ(domains[i].rfind("launchertest-", 0), 0u) << domains[i];
    EXPECT_EQ(domains[i].size(), std::string("launchertest-").size() + 12) << domains[i];
    EXPECT_EQ(domain_of(m + "/cam/flotillad.conf"), domains[i]);
  }
  EXPECT_NE(domains[0], domains[1]);
  cleanup(dir);
}

// Tests that lockstep refuses a fleet whose vehicles tick at different rates, naming both.
TEST(FleetLauncher, LockstepNeedsOneLoopRate) {
  const std::string dir = make_temp_dir("launcher");
  Scenario s = mini_scenario();
  std::vector<ResolvedVehicle> vehicles = resolve(s);
  vehicles[1].settings["loop.hz"] = "20";
  MissionResult r;
  const Status st = run_mission(s, vehicles, LaunchOptions{FLOTILLAD_PATH, dir + "/m", false, 0, nullptr}, r);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("same loop.hz"), std::string::npos) << st.message();
  EXPECT_NE(st.message().find("cam has 20"), std::string::npos) << st.message();
  cleanup(dir);
}

// Tests that what only a daemon start would find is found before launching: an unknown algorithm, an
// impossible sim setting, and (lockstep) two loop rates, one line each naming the vehicle.
TEST(FleetLauncher, CheckFleetConfigFindsWhatADaemonWouldRefuse) {
  const Scenario s = mini_scenario();
  std::vector<ResolvedVehicle> vehicles = resolve(s);
  EXPECT_TRUE(check_fleet_config(s, vehicles).empty());
  vehicles[1].settings["algorithm"] = "teleport";
  vehicles[2].settings["loop.hz"] = "20";
  const std::vector<std::string> errors = check_fleet_config(s, vehicles);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_NE(errors[0].find("vehicle cam: algorithm: unknown algorithm \"teleport\""), std::string::npos)
      << errors[0];
  EXPECT_NE(errors[1].find("same loop.hz"), std::string::npos) << errors[1];
}

// Tests that a launch whose daemon lost its port ("Address already in use", another process bound it
// between allocation and bind) is retried with fresh ports, and the mission then runs.
TEST(FleetLauncher, RetriesALaunchWhenADaemonLostItsPort) {
  const std::string dir = make_temp_dir("launcher");
  const std::string wrapper =
      write_wrapper(dir, "echo 'flotillad: transport: bind 127.0.0.1:1: Address already in use' >&2; exit 1");
  const Scenario s = mini_scenario();
  MissionResult r;
  ASSERT_TRUE(run_mission(s, resolve(s), LaunchOptions{wrapper, dir + "/m", false, 0, nullptr}, r).ok());
  EXPECT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.outcome.has_value());
  EXPECT_GE(line_count(dir + "/starts.txt"), 4u);  // the failed launch's daemon(s), then all three again
  cleanup(dir);
}

// Tests that a daemon failing to start for another reason is an error at once (not retried).
TEST(FleetLauncher, ADaemonThatCannotStartIsAnError) {
  const std::string dir = make_temp_dir("launcher");
  const std::string wrapper = write_wrapper(dir, "echo 'flotillad: hal: no such device' >&2; exit 1");
  const Scenario s = mini_scenario();
  MissionResult r;
  ASSERT_TRUE(run_mission(s, resolve(s), LaunchOptions{wrapper, dir + "/m", false, 0, nullptr}, r).ok());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("exited with code 1"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("no such device"), std::string::npos) << r.error;
  EXPECT_LE(line_count(dir + "/starts.txt"), 3u);  // one launch only
  cleanup(dir);
}

// Tests that a daemon dying mid-mission (after the start) makes the mission an error.
TEST(FleetLauncher, ADaemonDyingMidMissionIsAnError) {
  const std::string dir = make_temp_dir("launcher");
  const std::string wrapper =
      write_wrapper(dir, std::string(FLOTILLAD_PATH) + " \"$@\" & sleep 0.4; kill -KILL $!; exit 137");
  Scenario s = mini_scenario();
  s.time_scale = 20;  // 1 s of wall time: the kill lands mid-mission
  MissionResult r;
  ASSERT_TRUE(run_mission(s, resolve(s), LaunchOptions{wrapper, dir + "/m", false, 0, nullptr}, r).ok());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("exited with code 137"), std::string::npos) << r.error;
  cleanup(dir);
}

}  // namespace
}  // namespace flotilla::verify
