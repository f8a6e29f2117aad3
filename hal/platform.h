// The one interface every vehicle backend implements: Null, sim (sim_hal/), platypus, navio2, dronecan.
// The daemon calls it from the loop thread only; backends that do device I/O keep it on their own thread
// (or non-blocking) so that no call here blocks the loop.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace flotilla::hal {

/// Local Cartesian position in metres in the fleet frame: x east, y north, z up (see docs/FRAMES.md).
using Position = Eigen::Vector3d;

/// What move_to reports each time it is called.
enum class MoveStatus : uint8_t {
  kMoving,   ///< on the way to the target
  kArrived,  ///< within tolerance of the target
  kError,    ///< cannot move (failed platform, no position fix, ...)
};

/// Status flags, a bit set mirrored into the KB as agent.{id}.status (see docs/KB.md).
enum StatusFlag : uint32_t {
  kStatusOk = 1u << 0,               ///< platform healthy
  kStatusMoving = 1u << 1,           ///< a move is in progress
  kStatusReducedSensing = 1u << 2,   ///< a sensor is lost or stale (e.g. no GPS fix)
  kStatusReducedMovement = 1u << 3,  ///< an actuator is lost or limited
  kStatusFailed = 1u << 4,           ///< the platform cannot operate
};

/// Estimated pose as the platform believes it (noisy for sim and real sensors alike).
struct Pose {
  Position position = Position::Zero();  ///< metres, fleet frame
  double heading_rad = 0.0;              ///< yaw, radians counter-clockwise from east (x axis), in (-pi, pi]
  double speed_mps = 0.0;                ///< ground speed, metres per second
};

/// One measured value beyond pose, battery and status (e.g. a barometer's pressure), which the daemon
/// publishes as agent.{id}.<name>.
struct SensorValue {
  std::string_view name;  ///< static text, a KB key suffix with its unit: "baro.pressure_pa"
  double value = 0.0;
};

/// A vehicle backend.
class Platform {
 public:
  Platform() = default;
  Platform(const Platform&) = delete;
  Platform& operator=(const Platform&) = delete;
  virtual ~Platform() = default;

  /// Short backend name, e.g. "null", "sim", "platypus".
  virtual std::string_view name() const = 0;

  /// Monitor step: reads sensors (or advances the simulation to `now_s`) and refreshes pose/battery/status.
  /// @param now_s the loop's clock in seconds (virtual time under SIL).
  virtual void sense(double now_s) = 0;

  /// Commands motion toward `target` and reports progress; called every tick while a move is wanted.
  /// @param tolerance_m arrival radius in metres.
  virtual MoveStatus move_to(const Position& target, double tolerance_m) = 0;

  /// Like move_to(), for a target that moves at `velocity_mps` (ENU, metres per second; a formation slot):
  /// a backend whose guidance can match a target's velocity (sim: Guidance::follow) keeps station on it
  /// instead of lagging behind. Optional: backends without it keep this default, which is move_to().
  virtual MoveStatus follow(const Position& target, const Eigen::Vector3d& velocity_mps, double tolerance_m) {
    (void)velocity_mps;
    return move_to(target, tolerance_m);
  }

  /// Commands the actuators to a safe neutral (zero thrust, rudder centred, hover/brake).
  virtual void stop() = 0;

  /// Latest estimated pose from sense().
  virtual Pose pose() const = 0;

  /// Battery state of charge in percent (0..100), or a negative value if unknown.
  virtual double battery_percent() const { return -1.0; }

  /// Bit set of StatusFlag.
  virtual uint32_t status() const = 0;

  /// Extra sensor values as of the last sense(), for the knowledge base; a sensor without a current reading
  /// is left out (and shows as kStatusReducedSensing). Backends without extra sensors keep this default.
  virtual std::vector<SensorValue> sensor_values() const { return {}; }

  /// Why a device this backend needs is lost (unplugged, removed or down: ENODEV, ENXIO, ENETDOWN, EIO, a
  /// vanished sysfs file, ...), or empty while its devices work. A lost backend reports kStatusFailed and
  /// does not recover by itself: ReopeningPlatform destroys it and builds a new one. Backends without
  /// devices, or that reopen by themselves (platypus), keep this default.
  virtual std::string lost_reason() const { return {}; }

  /// The true pose, known only to simulated platforms (for scoring and recording; algorithms must use
  /// pose()). Real hardware has no such thing and returns nullopt.
  virtual std::optional<Pose> true_pose() const { return std::nullopt; }
};

}  // namespace flotilla::hal
