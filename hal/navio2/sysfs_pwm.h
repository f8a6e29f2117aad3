// SysfsPwm: one PWM output through the kernel's sysfs PWM class (Navio2: RCIO at /sys/class/pwm/pwmchip0).
//   <root>/export          write "N" to create <root>/pwmN
//   <root>/pwmN/period     period in nanoseconds
//   <root>/pwmN/duty_cycle pulse width in nanoseconds (never above period; the kernel refuses that)
//   <root>/pwmN/enable     "1" on, "0" off
// The root is configurable (navio2.pwm_root) so tests run on a temporary directory tree. Opening never
// sleeps: it runs on the loop thread (Navio2Platform::create, from hal::ReopeningPlatform's rebuilds).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "hal/result.h"
#include "kb/status.h"

namespace flotilla::hal::navio2 {

/// Standard servo/ESC frame: 50 Hz = 20 ms.
inline constexpr uint64_t kServoPeriodNs = 20'000'000;

/// One exported PWM channel.
class SysfsPwm {
 public:
  /// Opens channel `channel` under `root` and sets the period (duty 0, disabled). Never waits: if pwmN is
  /// missing it writes "N" to `root`/export once and looks once more; a channel the kernel (or udev) has not
  /// finished yet fails with "<root>/pwmN did not appear after export (not ready yet)", and a later call (the
  /// next rebuild, navio2.reopen_s on) finds it. Other failures name the file and errno text.
  static Result<std::unique_ptr<SysfsPwm>> open(const std::filesystem::path& root, unsigned channel,
                                                uint64_t period_ns = kServoPeriodNs);

  /// Sets the pulse width in nanoseconds. Fails if above the period ("duty_ns 30000000 exceeds period_ns
  /// 20000000").
  Status set_duty_ns(uint64_t duty_ns);
  /// Sets the pulse width in microseconds (servo convention, 1000..2000 typical).
  Status set_pulse_us(double pulse_us);
  /// Changes the period; lowers the duty first if it would exceed the new period.
  Status set_period_ns(uint64_t period_ns);
  /// Turns the output on or off.
  Status set_enabled(bool enabled);

  /// Channel number.
  unsigned channel() const { return channel_; }
  /// Last period and duty written, nanoseconds.
  uint64_t period_ns() const { return period_ns_; }
  uint64_t duty_ns() const { return duty_ns_; }

 private:
  SysfsPwm(std::filesystem::path dir, unsigned channel) : dir_(std::move(dir)), channel_(channel) {}
  Status write_attribute(const char* name, const std::string& value);

  std::filesystem::path dir_;
  unsigned channel_;
  uint64_t period_ns_ = 0;
  uint64_t duty_ns_ = 0;
};

/// Writes `value` to the sysfs attribute `path` in one write() (truncating, so plain files behave alike).
Status write_sysfs(const std::filesystem::path& path, const std::string& value);
/// Reads a sysfs attribute, without its trailing newline.
Result<std::string> read_sysfs(const std::filesystem::path& path);

}  // namespace flotilla::hal::navio2
