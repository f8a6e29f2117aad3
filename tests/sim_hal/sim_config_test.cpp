#include "sim_hal/sim_config.h"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

namespace flotilla::sim {
namespace {

// Tests that the default config passes validation.
TEST(SimConfig, DefaultsAreValid) {
  const Status s = validate_sim_config(SimConfig{});
  EXPECT_TRUE(s.ok()) << s.message();
}

// Tests, for every key of the table, that get -> set of the same text -> get is the identity on the defaults.
TEST(SimConfig, EveryKeyRoundTripsItsDefault) {
  std::set<std::string_view> names;
  for (const SimConfigKey& k : sim_config_keys()) {
    EXPECT_TRUE(names.insert(k.key).second) << "duplicate key " << k.key;
    EXPECT_EQ(k.key.substr(0, 4), "sim.") << k.key;
    EXPECT_FALSE(k.description.empty()) << k.key;
    SimConfig c;
    const std::string before = k.get(c);
    const Status s = k.set(c, before);
    ASSERT_TRUE(s.ok()) << k.key << ": " << s.message();
    EXPECT_EQ(k.get(c), before) << k.key;
  }
  EXPECT_GE(names.size(), 30u);
}

// Tests that every numeric key rejects a value far above its bound and leaves the config unchanged.
TEST(SimConfig, EveryNumericKeyRejectsOutOfRange) {
  for (const SimConfigKey& k : sim_config_keys()) {
    if (k.key == "sim.model" || k.key == "sim.seed") continue;
    SimConfig c;
    const std::string before = k.get(c);
    const Status s = set_sim_config(c, k.key, "1e12");
    EXPECT_FALSE(s.ok()) << k.key;
    EXPECT_EQ(k.get(c), before) << k.key;
  }
}

// Tests that an out-of-range value names the key, the value, the bounds and the unit.
TEST(SimConfig, OutOfRangeMessageNamesKeyValueAndLimit) {
  SimConfig c;
  const Status s = set_sim_config(c, "sim.gps_sigma_m", "-1");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "sim.gps_sigma_m: value -1 outside [0, 50] m");
}

// Tests that degree keys are stored in radians and printed back in degrees.
TEST(SimConfig, HeadingDegreesAreStoredAsRadians) {
  SimConfig c;
  ASSERT_TRUE(set_sim_config(c, "sim.heading_deg", "90").ok());
  EXPECT_NEAR(c.heading_rad, M_PI / 2.0, 1e-15);
  EXPECT_EQ(get_sim_config(c, "sim.heading_deg").value(), "90");
}

// Tests that vector keys take x,y (z then 0) or x,y,z, and reject other counts.
TEST(SimConfig, VectorKeysParseComponents) {
  SimConfig c;
  ASSERT_TRUE(set_sim_config(c, "sim.start", "3,-4.5,2").ok());
  EXPECT_EQ(c.start_m, Eigen::Vector3d(3.0, -4.5, 2.0));
  ASSERT_TRUE(set_sim_config(c, "sim.start", "1, 2").ok());
  EXPECT_EQ(c.start_m, Eigen::Vector3d(1.0, 2.0, 0.0));
  ASSERT_TRUE(set_sim_config(c, "sim.current", "0.2,-0.3").ok());
  EXPECT_EQ(c.environment.current_mps, Eigen::Vector2d(0.2, -0.3));
  const Status s = set_sim_config(c, "sim.current", "1,2,3");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "sim.current: '1,2,3' needs 2 comma-separated numbers (vx,vy m/s)");
  const Status t = set_sim_config(c, "sim.current", "0.1,9");
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.message(), "sim.current: component 2 value 9 outside [-5, 5] vx,vy m/s");
}

// Tests that an unknown model is rejected with the list of known ones.
TEST(SimConfig, UnknownModelListsKnownModels) {
  SimConfig c;
  const Status s = set_sim_config(c, "sim.model", "blimp");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "sim.model: unknown model 'blimp' (known: boat, quadcopter)");
  EXPECT_EQ(c.model, "boat");
}

// Tests that the seed accepts the full unsigned 64-bit range and rejects signs and junk.
TEST(SimConfig, SeedIsUnsigned64) {
  SimConfig c;
  ASSERT_TRUE(set_sim_config(c, "sim.seed", "18446744073709551615").ok());
  EXPECT_EQ(c.seed, 18446744073709551615ull);
  EXPECT_FALSE(set_sim_config(c, "sim.seed", "-1").ok());
  EXPECT_FALSE(set_sim_config(c, "sim.seed", "12x").ok());
  EXPECT_FALSE(set_sim_config(c, "sim.seed", "").ok());
}

// Tests that an unknown key is reported key first (callers prefix it, e.g. "vehicle.a.").
TEST(SimConfig, UnknownKeyIsReported) {
  SimConfig c;
  const Status s = set_sim_config(c, "sim.warp", "2");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "sim.warp: unknown key (see flotillad --help-config)");
  const hal::Result<std::string> g = get_sim_config(c, "sim.warp");
  ASSERT_FALSE(g.ok());
  EXPECT_EQ(g.error(), "sim.warp: unknown key (see flotillad --help-config)");
}

// Tests that parse_sim_config applies key=value lines, skipping comments and blanks.
TEST(SimConfig, ParseAppliesLines) {
  const auto r =
      parse_sim_config({"# a comment", "", "sim.model = quadcopter", "sim.seed=42", "sim.wind=3,-1\r"});
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value().model, "quadcopter");
  EXPECT_EQ(r.value().seed, 42u);
  EXPECT_EQ(r.value().environment.wind_mps, Eigen::Vector2d(3.0, -1.0));
}

// Tests that the first bad line fails the whole parse with its message.
TEST(SimConfig, ParseIsAllOrNothing) {
  const auto r = parse_sim_config({"sim.seed=5", "sim.gps_hz=0", "sim.model=quadcopter"});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "sim.gps_hz: value 0 outside [0.1, 100] Hz");
  EXPECT_FALSE(parse_sim_config({"sim.seed"}).ok());
}

// Tests that cross-field validation rejects a cruise speed above the boat's maximum speed.
TEST(SimConfig, ValidateRejectsCruiseAboveMax) {
  const auto r = parse_sim_config({"sim.boat.max_speed_mps=1", "sim.boat.cruise_speed_mps=1.5"});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "sim.boat.cruise_speed_mps: value 1.5 exceeds sim.boat.max_speed_mps 1");
}

// Tests that validation catches a struct filled in code with an out-of-range field.
TEST(SimConfig, ValidateRejectsOutOfRangeStructField) {
  SimConfig c;
  c.sensors.gps_rate_hz = 0.0;
  const Status s = validate_sim_config(c);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "sim.gps_hz: value 0 outside [0.1, 100] Hz");
}

}  // namespace
}  // namespace flotilla::sim
