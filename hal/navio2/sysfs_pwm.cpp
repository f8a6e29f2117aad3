#include "hal/navio2/sysfs_pwm.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "kb/unique_fd.h"

namespace flotilla::hal::navio2 {

Status write_sysfs(const std::filesystem::path& path, const std::string& value) {
  UniqueFd fd(::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC));
  if (fd.get() < 0) return Status::error("open " + path.string() + ": " + std::strerror(errno));
  const ssize_t n = ::write(fd.get(), value.data(), value.size());
  if (n != static_cast<ssize_t>(value.size())) {
    return Status::error("write '" + value + "' to " + path.string() + ": " +
                         (n < 0 ? std::strerror(errno) : "short write"));
  }
  return Status{};
}

Result<std::string> read_sysfs(const std::filesystem::path& path) {
  UniqueFd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0)
    return Result<std::string>::failure("open " + path.string() + ": " + std::strerror(errno));
  char buf[128];
  const ssize_t n = ::read(fd.get(), buf, sizeof buf);
  if (n < 0) return Result<std::string>::failure("read " + path.string() + ": " + std::strerror(errno));
  std::string s(buf, static_cast<size_t>(n));
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return Result<std::string>(std::move(s));
}

Result<std::unique_ptr<SysfsPwm>> SysfsPwm::open(const std::filesystem::path& root, unsigned channel,
                                                 uint64_t period_ns) {
  using R = Result<std::unique_ptr<SysfsPwm>>;
  if (period_ns == 0) return R::failure("period_ns 0 must be positive");
  const std::filesystem::path dir = root / ("pwm" + std::to_string(channel));
  std::error_code ec;
  if (!std::filesystem::exists(dir / "period", ec)) {
    // pwmN exists without its attributes only while the kernel/udev are still at it: do not export twice
    // (the kernel answers EBUSY), just look again on the next attempt.
    if (!std::filesystem::is_directory(dir, ec)) {
      Status s = write_sysfs(root / "export", std::to_string(channel));
      if (!s.ok()) return R::failure(s.message());
    }
    // The kernel creates pwmN during the write; udev may still be fixing permissions. No waiting here (the
    // loop thread runs this): a later attempt finds it.
    if (!std::filesystem::exists(dir / "period", ec))
      return R::failure(dir.string() + " did not appear after export (not ready yet)");
  }
  auto pwm = std::unique_ptr<SysfsPwm>(new SysfsPwm(dir, channel));
  if (Status s = pwm->set_enabled(false); !s.ok()) return R::failure(s.message());
  if (Status s = pwm->write_attribute("duty_cycle", "0"); !s.ok()) return R::failure(s.message());
  if (Status s = pwm->set_period_ns(period_ns); !s.ok()) return R::failure(s.message());
  return R(std::move(pwm));
}

Status SysfsPwm::write_attribute(const char* name, const std::string& value) {
  return write_sysfs(dir_ / name, value);
}

Status SysfsPwm::set_duty_ns(uint64_t duty_ns) {
  if (duty_ns > period_ns_) {
    return Status::error("duty_ns " + std::to_string(duty_ns) + " exceeds period_ns " +
                         std::to_string(period_ns_));
  }
  Status s = write_attribute("duty_cycle", std::to_string(duty_ns));
  if (s.ok()) duty_ns_ = duty_ns;
  return s;
}

Status SysfsPwm::set_pulse_us(double pulse_us) {
  if (!(pulse_us >= 0.0)) return Status::error("pulse_us " + std::to_string(pulse_us) + " must be >= 0");
  return set_duty_ns(static_cast<uint64_t>(std::llround(pulse_us * 1000.0)));
}

Status SysfsPwm::set_period_ns(uint64_t period_ns) {
  if (period_ns == 0) return Status::error("period_ns 0 must be positive");
  if (duty_ns_ > period_ns) {
    if (Status s = write_attribute("duty_cycle", "0"); !s.ok()) return s;
    duty_ns_ = 0;
  }
  Status s = write_attribute("period", std::to_string(period_ns));
  if (s.ok()) period_ns_ = period_ns;
  return s;
}

Status SysfsPwm::set_enabled(bool enabled) {
  return write_attribute("enable", enabled ? "1" : "0");
}

}  // namespace flotilla::hal::navio2
