#include "verify/sil/scenario.h"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "verify/sil/derived_inputs.h"
#include "verify/sil/trial_setup.h"

namespace flotilla::verify {
namespace {

Scenario parse(const std::string& text, std::vector<std::string>& errors) {
  Scenario s;
  parse_scenario(text, "t.conf", s, errors);
  return s;
}

// Tests that defaults apply to every vehicle unless the vehicle sets the key, and vehicle order is kept.
TEST(Scenario, MergesDefaultsIntoVehicles) {
  std::vector<std::string> errors;
  Scenario s = parse(
      "mission.duration_s = 60\ndefaults.loop.hz = 20\nvehicle.b.loop.hz = 5\nvehicle.a.role = vip\n"
      "vehicle.b.role = photographer\n",
      errors);
  ASSERT_TRUE(errors.empty()) << errors[0];
  ASSERT_EQ(s.vehicles.size(), 2u);
  EXPECT_EQ(s.vehicles[0].id, "b");
  EXPECT_EQ(s.vehicles[0].settings.at("loop.hz"), "5");
  EXPECT_EQ(s.vehicles[1].settings.at("loop.hz"), "20");
  EXPECT_EQ(s.vehicles[1].role, "vip");
  EXPECT_EQ(s.duration_s, 60);
}

// Tests that a bad --set override is named "--set", not a line past the end of the file, and that overrides
// win over the file.
TEST(Scenario, OverrideErrorsNameTheOption) {
  char path[] = "/tmp/flotilla-scenario-XXXXXX";
  const int fd = ::mkstemp(path);
  ASSERT_GE(fd, 0);
  ::close(fd);
  std::ofstream(path) << "mission.duration_s = 60\nvehicle.a.role = vip\n";
  Scenario s;
  std::vector<std::string> errors;
  load_scenario(path, {"mission.duration_s = 30", "bogus = 1"}, s, errors);
  ::unlink(path);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rfind("--set: bogus: unknown scenario key", 0), 0u) << errors[0];
  EXPECT_EQ(s.duration_s, 30);
}

// Tests that bad keys and values are reported with file, line and key; daemon keys are checked by its table.
TEST(Scenario, ReportsBadLines) {
  std::vector<std::string> errors;
  (void)parse(
      "mission.duration_s = -1\nvehicle.a.loop.hz = 0\nvehicle.a.role = king\nbogus = 1\nvehicle.a b.hal = "
      "sim\n",
      errors);
  ASSERT_EQ(errors.size(), 5u);
  EXPECT_NE(errors[0].find("t.conf:1: mission.duration_s"), std::string::npos) << errors[0];
  EXPECT_NE(errors[1].find("t.conf:2: vehicle.a.loop.hz"), std::string::npos) << errors[1];
  EXPECT_NE(errors[2].find("t.conf:3: vehicle.a.role"), std::string::npos) << errors[2];
  EXPECT_NE(errors[3].find("t.conf:4: bogus: unknown scenario key"), std::string::npos) << errors[3];
  EXPECT_NE(errors[4].find("t.conf:5:"), std::string::npos) << errors[4];
}

// Tests that mission.lockstep is on by default and takes only true or false.
TEST(Scenario, LockstepIsABoolean) {
  std::vector<std::string> errors;
  EXPECT_TRUE(parse("mission.lockstep = false\nvehicle.a.hal = sim\n", errors).lockstep == false);
  EXPECT_TRUE(errors.empty());
  EXPECT_TRUE(parse("vehicle.a.hal = sim\n", errors).lockstep);
  (void)parse("mission.lockstep = maybe\nvehicle.a.hal = sim\n", errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("t.conf:1: mission.lockstep: expected true or false"), std::string::npos)
      << errors[0];
}

// Tests that ${NAME} must name a declared input, and that inputs substitute per trial deterministically.
TEST(Scenario, SubstitutesInputsPerTrial) {
  std::vector<std::string> errors;
  Scenario s = parse("input.speed = uniform(1,2)\nvehicle.a.sim.boat.cruise_speed_mps = ${speed}\n", errors);
  ASSERT_TRUE(errors.empty());
  ASSERT_TRUE(check_scenario(s).ok());
  TrialInputs in1, in2, other;
  ASSERT_TRUE(draw_trial_inputs(s, 7, 3, in1).ok());
  ASSERT_TRUE(draw_trial_inputs(s, 7, 3, in2).ok());
  ASSERT_TRUE(draw_trial_inputs(s, 7, 4, other).ok());
  EXPECT_EQ(in1.values[0].second.text(), in2.values[0].second.text());
  EXPECT_NE(in1.values[0].second.text(), other.values[0].second.text());
  std::vector<ResolvedVehicle> v;
  ASSERT_TRUE(resolve_vehicles(s, in1, v).ok());
  const double speed = std::stod(v[0].settings.at("sim.boat.cruise_speed_mps"));
  EXPECT_GT(speed, 1.0);
  EXPECT_LT(speed, 2.0);

  Scenario bad = parse("vehicle.a.sim.seed = ${nope}\n", errors);
  Status st = check_scenario(bad);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("${nope} is not a declared input"), std::string::npos) << st.message();
}

// Tests that start_polar places a vehicle at a bearing and distance from another's start.
TEST(Scenario, ResolvesPolarStarts) {
  std::vector<std::string> errors;
  Scenario s = parse("vehicle.vip.sim.start = 10,20\nvehicle.p.start_polar = vip,90,5\n", errors);
  ASSERT_TRUE(errors.empty());
  TrialInputs in;
  ASSERT_TRUE(draw_trial_inputs(s, 1, 0, in).ok());
  std::vector<ResolvedVehicle> v;
  ASSERT_TRUE(resolve_vehicles(s, in, v).ok());
  EXPECT_EQ(v[1].settings.at("sim.start"), "10.000,25.000");
}

// Tests that an input's spec may use an earlier input ("between 5 m and the photographer's start"), and that
// a later or undeclared one is refused at check time.
TEST(Scenario, InputSpecsMayUseEarlierInputs) {
  std::vector<std::string> errors;
  Scenario s = parse(
      "input.far = uniform(20, 40)\ninput.near = uniform(5, ${far})\nvehicle.a.sim.start = 0,0\n", errors);
  ASSERT_TRUE(errors.empty());
  ASSERT_TRUE(check_scenario(s).ok());
  for (uint64_t trial = 0; trial < 200; ++trial) {
    TrialInputs in;
    ASSERT_TRUE(draw_trial_inputs(s, 3, trial, in).ok());
    const double far = in.values[0].second.number, near = in.values[1].second.number;
    EXPECT_GT(near, 5.0);
    EXPECT_LT(near, far);
  }
  std::vector<InputSpec> specs;
  const Status fixed = scenario_input_specs(s, specs);  // importance sampling needs fixed bounds
  ASSERT_FALSE(fixed.ok());
  EXPECT_NE(fixed.message().find("input.near"), std::string::npos) << fixed.message();

  Scenario later = parse(
      "input.near = uniform(5, ${far})\ninput.far = uniform(20, 40)\nvehicle.a.sim.start = 0,0\n", errors);
  const Status st = check_scenario(later);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("input.near"), std::string::npos) << st.message();
}

// Tests mission.protector_count: only the first N protectors are launched and ${protectors} lists them.
TEST(Scenario, ProtectorCountLaunchesTheFirstN) {
  std::vector<std::string> errors;
  Scenario s = parse(
      "input.n = int(1, 3)\nmission.protector_count = ${n}\n"
      "vehicle.vip.role = vip\nvehicle.vip.sim.start = 0,0\n"
      "role.protector.algorithm.args.protectors = ${protectors}\n"
      "vehicle.a.role = protector\nvehicle.b.role = protector\nvehicle.c.role = protector\n"
      "vehicle.c.start_polar = vip,0,3\n",
      errors);
  ASSERT_TRUE(errors.empty()) << errors.front();
  ASSERT_TRUE(check_scenario(s).ok());
  std::set<size_t> seen;
  for (uint64_t trial = 0; trial < 30; ++trial) {
    TrialInputs in;
    ASSERT_TRUE(draw_trial_inputs(s, 1, trial, in).ok());
    const auto n = static_cast<size_t>(in.values[0].second.number);
    std::vector<ResolvedVehicle> v;
    ASSERT_TRUE(resolve_vehicles(s, in, v).ok());
    ASSERT_EQ(v.size(), 1 + n);
    const std::string expected = std::string("a,b,c").substr(0, 2 * n - 1);
    for (size_t i = 1; i < v.size(); ++i) EXPECT_EQ(v[i].settings.at("algorithm.args.protectors"), expected);
    seen.insert(n);
  }
  EXPECT_EQ(seen.size(), 3u);

  Scenario too_many = parse("mission.protector_count = 2\nvehicle.a.role = protector\n", errors);
  TrialInputs in;
  ASSERT_TRUE(draw_trial_inputs(too_many, 1, 0, in).ok());
  std::vector<ResolvedVehicle> v;
  const Status st = resolve_vehicles(too_many, in, v);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("mission.protector_count"), std::string::npos) << st.message();
}

// Tests the paper's derived inputs: P0's and P1's distance from the VIP, angle from the photographer's
// bearing, and P0's side, from the start positions; and that an input may not take a derived name.
TEST(Scenario, DerivedInputsFromStartPositions) {
  std::vector<ResolvedVehicle> v = {{"vip", "vip", {{"sim.start", "0.000,0.000"}}},
                                    {"cam", "photographer", {{"sim.start", "0.000,30.000"}}},
                                    {"p0", "protector", {{"sim.start", "3.000,4.000"}}},
                                    {"p1", "protector", {{"sim.start", "0.000,-2.000"}}},
                                    {"p2", "protector", {{"sim.start", "1.000,1.000"}}}};
  std::vector<std::pair<std::string, std::string>> d;
  ASSERT_TRUE(compute_derived_inputs(v, d).ok());
  std::map<std::string, std::string> m(d.begin(), d.end());
  EXPECT_EQ(m["n_p"], "3");
  EXPECT_EQ(m["dist0"], "5.0000");
  EXPECT_EQ(m["dist1"], "2.0000");
  EXPECT_NEAR(std::stod(m["theta0"]), 36.8699, 1e-3);  // atan(3/4) off north
  EXPECT_EQ(m["theta1"], "180.0000");
  EXPECT_EQ(m["side0"], "right");  // east of a photographer due north, looking from the VIP
  v.resize(3);
  EXPECT_FALSE(compute_derived_inputs(v, d).ok());

  std::vector<std::string> errors;
  Scenario s = parse(
      "mission.derived_inputs = true\ninput.theta0 = uniform(0,1)\nvehicle.a.sim.start = 0,0\n", errors);
  const Status st = check_scenario(s);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("derived"), std::string::npos) << st.message();
}

// Tests that every shipped scenario loads, and that trial 0 of each draws, resolves and (where asked) derives
// its inputs: a scenario that only fails when a campaign starts is a broken file.
TEST(Scenario, EveryShippedScenarioResolves) {
  size_t checked = 0;
  for (const auto& e :
       std::filesystem::recursive_directory_iterator(std::string(FLOTILLA_SOURCE_DIR) + "/scenarios")) {
    if (e.path().extension() != ".conf") continue;
    SCOPED_TRACE(e.path().string());
    Scenario s;
    std::vector<std::string> errors;
    load_scenario(e.path().string(), {}, s, errors);
    ASSERT_TRUE(errors.empty()) << errors.front();
    TrialInputs in;
    ASSERT_TRUE(draw_trial_inputs(s, 1, 0, in).ok());
    std::vector<ResolvedVehicle> v;
    const Status resolved = resolve_vehicles(s, in, v);
    ASSERT_TRUE(resolved.ok()) << resolved.message();
    if (s.derived_inputs) {
      std::vector<std::pair<std::string, std::string>> d;
      const Status derived = compute_derived_inputs(v, d);
      EXPECT_TRUE(derived.ok()) << derived.message();
    }
    ++checked;
  }
  EXPECT_GE(checked, 15u);
}

}  // namespace
}  // namespace flotilla::verify
