#include "hal/reopening_platform.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace flotilla::hal {
namespace {

// What the fake device and the test share: whether the device can be opened, and a way to lose it.
struct FakeDevice {
  bool present = true;
  std::string lost;           // non-empty: the open backend reports this loss
  bool lose_on_move = false;  // the next move_to loses the device (a write failing mid-command)
  int builds = 0;
  int destroyed = 0;
  int moves = 0;
};

class FakeBackend final : public Platform {
 public:
  explicit FakeBackend(FakeDevice& d) : d_(d) {}
  ~FakeBackend() override { ++d_.destroyed; }
  std::string_view name() const override { return "fake"; }
  void sense(double now_s) override { pose_.position.x() = now_s; }
  MoveStatus move_to(const Position&, double) override {
    ++d_.moves;
    if (d_.lose_on_move) d_.lost = "write: No such device";
    return MoveStatus::kMoving;
  }
  void stop() override {}
  Pose pose() const override { return pose_; }
  double battery_percent() const override { return 80.0; }
  uint32_t status() const override { return d_.lost.empty() ? kStatusOk : kStatusFailed; }
  std::string lost_reason() const override { return d_.lost; }
  std::vector<SensorValue> sensor_values() const override { return {{"baro.altitude_m", 12.5}}; }

 private:
  FakeDevice& d_;
  Pose pose_;
};

class ReopeningPlatformTest : public ::testing::Test {
 protected:
  ReopeningPlatform make(double reopen_s = 2.0) {
    auto build = [this](double) -> Result<std::unique_ptr<Platform>> {
      if (!dev.present) return Result<std::unique_ptr<Platform>>::failure("open /dev/fake0: No such file");
      ++dev.builds;
      dev.lost.clear();
      return std::unique_ptr<Platform>(std::make_unique<FakeBackend>(dev));
    };
    auto log = [this](ReopeningPlatform::LogLevel level, const std::string& line) {
      lines.push_back((level == ReopeningPlatform::LogLevel::kWarn ? "warn " : "info ") + line);
    };
    return ReopeningPlatform("fake", build, reopen_s, log);
  }

  FakeDevice dev;
  std::vector<std::string> lines;
};

// Tests that a missing device at start is a failed status, retried every reopen_s and logged once.
TEST_F(ReopeningPlatformTest, MissingAtStartRetriesAndLogsOnce) {
  dev.present = false;
  ReopeningPlatform p = make();
  for (double t = 0.0; t < 5.0; t += 0.25) p.sense(t);
  EXPECT_FALSE(p.built());
  EXPECT_EQ(p.status(), kStatusFailed);
  EXPECT_EQ(p.move_to(Position(1, 0, 0), 1.0), MoveStatus::kError);
  EXPECT_EQ(p.battery_percent(), -1.0);
  EXPECT_EQ(p.failures(), 3u);  // at 0, 2 and 4 s
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "warn hal=fake: open /dev/fake0: No such file (status failed; retrying every 2 s)");
  dev.present = true;
  p.sense(6.0);
  EXPECT_TRUE(p.built());
  EXPECT_EQ(p.status(), kStatusOk);
  EXPECT_EQ(lines.back(), "info hal=fake: devices open after 3 failed attempts");
}

// Tests that a device lost after a good start destroys the backend, keeps the last pose, refuses moves,
// logs the loss, waits reopen_s before the first reopen, and that the rebuilt backend works again.
TEST_F(ReopeningPlatformTest, LostAtRunTimeIsRebuiltAfterBackoff) {
  ReopeningPlatform p = make();
  p.sense(1.0);
  ASSERT_TRUE(p.built());
  ASSERT_EQ(lines, std::vector<std::string>{"info hal=fake: devices open"});
  dev.lost = "read /dev/fake0: No such device";
  p.sense(1.5);
  EXPECT_FALSE(p.built());
  EXPECT_EQ(dev.destroyed, 1);
  EXPECT_EQ(p.losses(), 1u);
  EXPECT_EQ(p.status(), kStatusFailed);
  EXPECT_EQ(p.pose().position.x(), 1.5) << "the last pose of the lost backend";
  EXPECT_EQ(p.move_to(Position(1, 0, 0), 1.0), MoveStatus::kError);
  EXPECT_EQ(dev.moves, 0);
  p.stop();
  EXPECT_EQ(
      lines.back(),
      "warn hal=fake: device lost: read /dev/fake0: No such device (status failed; reopening every 2 s)");
  p.sense(3.4);  // less than reopen_s after the loss
  EXPECT_EQ(dev.builds, 1);
  p.sense(3.5);
  EXPECT_TRUE(p.built());
  EXPECT_EQ(dev.builds, 2);
  EXPECT_EQ(p.status(), kStatusOk);
  EXPECT_EQ(p.move_to(Position(1, 0, 0), 1.0), MoveStatus::kMoving);
  EXPECT_EQ(lines.back(), "info hal=fake: devices reopened");
}

// Tests that while the lost device stays away each new reason is logged once, and the reopen counts the
// failed attempts.
TEST_F(ReopeningPlatformTest, LogsEachChangeOfReasonOnly) {
  ReopeningPlatform p = make(1.0);
  p.sense(0.0);
  dev.lost = "write: Network is down";
  dev.present = false;
  for (double t = 0.25; t < 10.0; t += 0.25) p.sense(t);
  EXPECT_EQ(p.failures(), 9u);  // at 1.25, 2.25, ..., 9.25 s
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[1],
            "warn hal=fake: device lost: write: Network is down (status failed; reopening every 1 s)");
  EXPECT_EQ(lines[2], "warn hal=fake: open /dev/fake0: No such file (status failed; reopening every 1 s)");
  EXPECT_EQ(p.reason(), "open /dev/fake0: No such file");
  dev.present = true;
  p.sense(10.5);
  EXPECT_TRUE(p.built());
  EXPECT_TRUE(p.reason().empty());
  EXPECT_EQ(lines.back(), "info hal=fake: devices reopened after 9 failed attempts");
}

// Tests that a loss found while commanding (the write in move_to fails) returns kError at once.
TEST_F(ReopeningPlatformTest, LossDuringMoveIsAnError) {
  ReopeningPlatform p = make();
  p.sense(0.0);
  dev.lose_on_move = true;
  EXPECT_EQ(p.move_to(Position(1, 0, 0), 1.0), MoveStatus::kError);
  EXPECT_FALSE(p.built());
  EXPECT_EQ(p.status(), kStatusFailed);
}

// Tests that a device that fails again after recovering is logged again (a flapping device is visible).
TEST_F(ReopeningPlatformTest, SameLossAfterRecoveryIsLoggedAgain) {
  ReopeningPlatform p = make();
  p.sense(0.0);
  dev.lost = "write: Network is down";
  p.sense(0.5);
  p.sense(2.5);
  ASSERT_TRUE(p.built());
  dev.lost = "write: Network is down";
  p.sense(3.0);
  EXPECT_EQ(p.losses(), 2u);
  int lost_lines = 0;
  for (const auto& l : lines) lost_lines += l.find("device lost") != std::string::npos;
  EXPECT_EQ(lost_lines, 2);
}

// Tests that the backend's extra sensor values pass through (the daemon publishes what the wrapper gives),
// and that there are none while no backend is built.
TEST_F(ReopeningPlatformTest, ForwardsSensorValuesOfTheBuiltBackend) {
  dev.present = false;
  ReopeningPlatform p = make();
  p.sense(0.0);
  EXPECT_TRUE(p.sensor_values().empty());
  dev.present = true;
  p.sense(2.5);
  ASSERT_TRUE(p.built());
  const std::vector<SensorValue> values = p.sensor_values();
  ASSERT_EQ(values.size(), 1u);
  EXPECT_EQ(values[0].name, "baro.altitude_m");
  EXPECT_DOUBLE_EQ(values[0].value, 12.5);
}

}  // namespace
}  // namespace flotilla::hal
