#include "hal/platypus/lutra_link.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <memory>

#include "hal/platypus/lutra_codec.h"
#include "tests/platypus/eboard_reports.h"
#include "tests/platypus/fake_eboard.h"
#include "tests/support/scoped_temp_dir.h"

namespace flotilla::hal::platypus {
namespace {

using testing::FakeEboard;
using testing::kGpsFixReport;

// The device path is a symlink in a temp dir, re-pointed at a new pty on replug (like udev's by-id links).
class LutraLinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    device_ = dir_.root() / "ttyACM0";
    plug();
    link_ = std::make_unique<LutraLink>(LutraLinkConfig{device_.string(), kDefaultBaud, 3.0, 1.0});
  }

  void plug() {
    board_ = std::make_unique<FakeEboard>();
    ASSERT_TRUE(board_->ok());
    std::filesystem::remove(device_);
    std::filesystem::create_symlink(board_->slave_path(), device_);
  }

  // Board sends `bytes`, then the link polls at `now_s`.
  void board_says(std::string_view bytes, double now_s) {
    ASSERT_TRUE(board_->send(bytes));
    link_->poll(now_s, /*timeout_ms=*/200);
  }

  flotilla::testing::ScopedTempDir dir_{"lutra"};
  std::filesystem::path device_;
  std::unique_ptr<FakeEboard> board_;
  std::unique_ptr<LutraLink> link_;
};

// Tests that garbage lines are counted and a report split across reads is still decoded.
TEST_F(LutraLinkTest, SurvivesGarbageAndSplitLines) {
  link_->poll(0.0, 0);
  ASSERT_TRUE(link_->connected()) << link_->last_error();
  const std::string gps = kGpsFixReport;
  board_says("Platypus e-board v4 booting...\n{\"s1\":{\"type\":\"gp", 0.1);
  EXPECT_FALSE(link_->telemetry().fix().has_value());
  board_says(gps.substr(gps.find("s\",")), 0.2);  // the rest of the split report
  ASSERT_TRUE(link_->telemetry().fix().has_value());
  board_says("{\"s4\":{\"type\":\"batt\n", 0.3);  // a report cut short by line noise
  board_says("{\"s4\":{\"type\":\"battery\",\"data\":\"14.800 0.000000 0\"}}\r\n", 0.4);
  ASSERT_TRUE(link_->telemetry().fix().has_value());
  EXPECT_NEAR(link_->telemetry().fix()->latitude_deg, 48.1173, 1e-9);
  EXPECT_DOUBLE_EQ(*link_->telemetry().battery_v(), 14.8);
  EXPECT_EQ(link_->stats().json_errors, 2u);  // the boot banner and the cut report
}

// Tests that a board that stops reporting is declared silent after silent_after_s.
TEST_F(LutraLinkTest, DetectsSilentBoard) {
  link_->poll(0.0, 0);
  board_says(kGpsFixReport, 1.0);
  link_->poll(3.9, 0);
  EXPECT_FALSE(link_->board_silent(3.9));
  link_->poll(4.1, 0);
  EXPECT_TRUE(link_->board_silent(4.1));
  EXPECT_TRUE(link_->connected());  // silent, not unplugged
}

// Tests that an unplug closes the port and a replug is picked up after the reopen interval.
TEST_F(LutraLinkTest, ReconnectsAfterUnplugAndReplug) {
  link_->poll(0.0, 0);
  ASSERT_TRUE(link_->connected());
  board_->unplug();
  link_->poll(0.5, 100);
  EXPECT_FALSE(link_->connected());
  EXPECT_EQ(link_->stats().disconnects, 1u);
  EXPECT_TRUE(link_->board_silent(0.5));
  plug();
  link_->poll(0.6, 0);
  EXPECT_FALSE(link_->connected());  // 0.6 s after the last open attempt (at 0.0): reopen_s is 1 s
  link_->poll(1.1, 0);
  ASSERT_TRUE(link_->connected()) << link_->last_error();
  board_says(kGpsFixReport, 1.2);
  EXPECT_TRUE(link_->telemetry().fix().has_value());
  EXPECT_EQ(link_->stats().opens, 2u);
}

// Tests that commands reach the board byte for byte.
TEST_F(LutraLinkTest, SendsCommandsToBoard) {
  link_->poll(0.0, 0);
  ASSERT_TRUE(link_->send(encode_thrust_rudder(0.5, -0.1)).ok());
  EXPECT_EQ(board_->receive(1000), "{\"m0\":{\"v\":0.500},\"s0\":{\"p\":-0.100}}\n");
}

// Tests that sending while closed fails with a message naming the config key.
TEST_F(LutraLinkTest, SendWhileClosedFails) {
  const Status s = link_->send(encode_arm());
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message().rfind("platypus.device " + device_.string() + " not open", 0), 0u) << s.message();
}

}  // namespace
}  // namespace flotilla::hal::platypus
