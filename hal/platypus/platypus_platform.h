// PlatypusPlatform: hal::Platform for a Platypus Lutra boat: LutraLink for I/O, SurfaceGuidance for move_to,
// the fleet EnuFrame for GPS -> local metres. Commands stream from sense() at every loop tick so the board's
// own failsafe (motors off after a few seconds without commands) only fires when this process stops.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "hal/geodesy.h"
#include "hal/guided_drive.h"
#include "hal/platform.h"
#include "hal/platypus/lutra_link.h"
#include "hal/result.h"
#include "hal/surface_guidance.h"

namespace flotilla::hal::platypus {

/// How the e-board drives the boat.
enum class LutraDrive : uint8_t {
  kThrustRudder,  ///< one thruster m0 and a rudder servo s0
  kDifferential,  ///< two thrusters m0 (left) and m1 (right)
};

/// Settings of a PlatypusPlatform (keys platypus.*; see docs/HARDWARE.md).
struct PlatypusConfig {
  LutraLinkConfig link;                          ///< platypus.device, .baud, .silent_after_s, .reopen_s
  LutraDrive drive = LutraDrive::kThrustRudder;  ///< platypus.mode = thrust_rudder | differential
  double full_thrust_speed_mps = 2.0;            ///< platypus.full_thrust_speed_mps: surge at thrust 1.0
  double full_turn_yaw_rate_rps = 1.0;  ///< platypus.full_turn_yaw_rate_rps: yaw rate at rudder/turn 1.0
  double rudder_sign = 1.0;             ///< platypus.rudder_sign: +1 if s0 p > 0 turns the boat left (CCW)
  double fix_timeout_s = 2.0;           ///< platypus.fix_timeout_s: older fixes count as lost
  double min_course_speed_mps = 0.3;    ///< below this the GPS course is not used as heading
  double battery_empty_v = 13.2;        ///< platypus.battery_empty_v: reported as 0 %
  double battery_full_v = 16.8;         ///< platypus.battery_full_v: reported as 100 %
  bool arm_on_connect = false;          ///< platypus.arm_on_connect: send {"e":{"cmd":"arm"}} on each open
  SurfaceGuidanceParams guidance;       ///< guidance tuning
};

/// Checks the ranges of `config`; the message names the key, the value and the limit.
Status validate_platypus_config(const PlatypusConfig& config);

/// A Lutra boat. Loop-thread only; no call blocks (serial I/O is non-blocking).
class PlatypusPlatform final : public Platform {
 public:
  /// Fails if the config is invalid; the device is opened by the first sense() (and reopened after unplug).
  [[nodiscard]] static Result<std::unique_ptr<PlatypusPlatform>> create(const PlatypusConfig& config,
                                                                        const EnuFrame& frame);

  std::string_view name() const override { return "platypus"; }

  /// Reads the board, refreshes the pose from the latest fix/heading, and streams the current command.
  void sense(double now_s) override;

  /// Runs guidance toward `target` and sets the command sent now and at each sense(). Returns kError (and
  /// commands neutral) with no fresh fix, a silent board, or a non-finite/negative target or tolerance.
  MoveStatus move_to(const Position& target, double tolerance_m) override;

  /// Neutral: zero thrust, rudder centred (sent at once and streamed).
  void stop() override;

  Pose pose() const override { return pose_; }
  double battery_percent() const override;
  uint32_t status() const override;

  /// The last command line streamed to the board.
  const std::string& last_command() const { return command_line_; }
  /// The link, for counters.
  const LutraLink& link() const { return link_; }

 private:
  PlatypusPlatform(const PlatypusConfig& config, const EnuFrame& frame);
  bool fix_fresh() const;
  void command(double surge_mps, double yaw_rate_rps);
  void send_now();

  PlatypusConfig config_;
  EnuFrame frame_;
  LutraLink link_;
  GuidedDrive drive_;
  Pose pose_;
  bool have_pose_ = false;
  double now_s_ = 0.0;
  bool was_connected_ = false;
  std::string command_line_;
};

}  // namespace flotilla::hal::platypus
