// ReopeningPlatform: a hal::Platform around a backend whose devices may be absent at start or lost later.
// It builds the backend once its devices open, and destroys and rebuilds it when the backend reports a lost
// device (Platform::lost_reason(): a spidev, PWM chip or CAN interface that failed after a good start).
// Without a backend it reports kStatusFailed, refuses moves, commands nothing, keeps the last known pose,
// and retries the build every `reopen_s` from sense(). It logs the first failure, every change of reason and
// each (re)open, never every retry. Used for hal=navio2 and hal=dronecan (platypus reopens in LutraLink).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "hal/platform.h"
#include "hal/result.h"

namespace flotilla::hal {

/// Wraps a backend that may be unbuildable (devices absent) or lost (devices gone). Loop-thread only; the
/// build runs on the calling thread, so a Builder must fail fast when its devices are absent.
class ReopeningPlatform final : public Platform {
 public:
  /// Builds the backend at `now_s` (the loop clock), opening its devices; fails naming the device and reason.
  using Builder = std::function<Result<std::unique_ptr<Platform>>(double now_s)>;
  /// How important a log line is.
  enum class LogLevel : uint8_t {
    kInfo,  ///< devices opened or reopened
    kWarn,  ///< a build failed or a device was lost
  };
  /// Receives each log line, e.g. "hal=dronecan: device lost: ... (status failed; reopening every 2 s)".
  using Log = std::function<void(LogLevel level, const std::string& line)>;

  /// @param name backend name reported before and after the build ("navio2", "dronecan").
  /// @param reopen_s seconds between build attempts (after a failed build or a loss), > 0 (else 1).
  /// @param log where the lines go; none if empty.
  ReopeningPlatform(std::string name, Builder build, double reopen_s, Log log = {});

  std::string_view name() const override { return name_; }
  /// Builds when due (the first sense() tries at once; after a loss, `reopen_s` later), then forwards to the
  /// backend; a backend that reports a lost device is destroyed here.
  void sense(double now_s) override;
  /// Forwards; kError without a backend or if the backend lost a device doing it.
  MoveStatus move_to(const Position& target, double tolerance_m) override;
  /// Forwards, like move_to().
  MoveStatus follow(const Position& target, const Eigen::Vector3d& velocity_mps, double tolerance_m) override;
  /// Forwards; nothing without a backend (there is nothing to command).
  void stop() override;
  /// The backend's pose; without one, the last pose a lost backend had (zero before the first build).
  Pose pose() const override;
  /// The backend's estimate; -1 (unknown) without one.
  double battery_percent() const override;
  /// The backend's status; kStatusFailed without one.
  uint32_t status() const override;
  std::optional<Pose> true_pose() const override;
  /// The backend's sensor values; none without one.
  std::vector<SensorValue> sensor_values() const override;

  /// True while a backend is built.
  bool built() const { return backend_ != nullptr; }
  /// The backend, or null; for counters.
  const Platform* backend() const { return backend_.get(); }
  /// Failed build attempts so far.
  uint64_t failures() const { return failures_; }
  /// Backends destroyed because they lost a device.
  uint64_t losses() const { return losses_; }
  /// Why there is no backend now (the last build error, or "device lost: ..."); empty while built.
  const std::string& reason() const { return reason_; }

 private:
  void try_build(double now_s);
  void drop_if_lost();
  void note_problem(std::string reason, const char* action);
  void log(LogLevel level, const std::string& line) const;

  std::string name_;
  Builder build_;
  double reopen_s_;
  Log log_;
  std::unique_ptr<Platform> backend_;
  bool tried_ = false;
  bool ever_built_ = false;
  double next_try_s_ = 0.0;
  double now_s_ = 0.0;
  uint64_t failures_ = 0;
  uint64_t failures_since_open_ = 0;
  uint64_t losses_ = 0;
  std::string reason_;
  Pose last_pose_;
};

}  // namespace flotilla::hal
