#include "hal/reopening_platform.h"

#include <cstdio>
#include <utility>

namespace flotilla::hal {

ReopeningPlatform::ReopeningPlatform(std::string name, Builder build, double reopen_s, Log log)
    : name_(std::move(name)),
      build_(std::move(build)),
      reopen_s_(reopen_s > 0.0 ? reopen_s : 1.0),
      log_(std::move(log)) {}

void ReopeningPlatform::log(LogLevel level, const std::string& line) const {
  if (log_) log_(level, "hal=" + name_ + ": " + line);
}

// Logs the first problem and every change of reason, not every retry.
void ReopeningPlatform::note_problem(std::string reason, const char* action) {
  if (reason != reason_) {
    char every[32];
    std::snprintf(every, sizeof every, "%g", reopen_s_);
    log(LogLevel::kWarn, reason + " (status failed; " + action + " every " + every + " s)");
  }
  reason_ = std::move(reason);
}

void ReopeningPlatform::try_build(double now_s) {
  tried_ = true;
  next_try_s_ = now_s + reopen_s_;
  auto built = build_(now_s);
  if (!built.ok()) {
    ++failures_;
    ++failures_since_open_;
    note_problem(built.error(), ever_built_ ? "reopening" : "retrying");
    return;
  }
  backend_ = std::move(built).value();
  std::string line = ever_built_ ? "devices reopened" : "devices open";
  if (failures_since_open_ > 0) {
    line += " after " + std::to_string(failures_since_open_) +
            (failures_since_open_ == 1 ? " failed attempt" : " failed attempts");
  }
  log(LogLevel::kInfo, line);
  ever_built_ = true;
  failures_since_open_ = 0;
  reason_.clear();
}

void ReopeningPlatform::drop_if_lost() {
  std::string why = backend_->lost_reason();
  if (why.empty()) return;
  last_pose_ = backend_->pose();
  backend_.reset();  // its destructor commands neutral where the devices it still has allow
  ++losses_;
  next_try_s_ = now_s_ + reopen_s_;  // the device just went away: give it time before the first reopen
  note_problem("device lost: " + why, "reopening");
}

void ReopeningPlatform::sense(double now_s) {
  now_s_ = now_s;
  if (!backend_ && (!tried_ || now_s >= next_try_s_)) try_build(now_s);
  if (!backend_) return;
  backend_->sense(now_s);
  drop_if_lost();
}

MoveStatus ReopeningPlatform::move_to(const Position& target, double tolerance_m) {
  if (!backend_) return MoveStatus::kError;
  const MoveStatus s = backend_->move_to(target, tolerance_m);
  drop_if_lost();
  return backend_ ? s : MoveStatus::kError;
}

MoveStatus ReopeningPlatform::follow(const Position& target, const Eigen::Vector3d& velocity_mps,
                                     double tolerance_m) {
  if (!backend_) return MoveStatus::kError;
  const MoveStatus s = backend_->follow(target, velocity_mps, tolerance_m);
  drop_if_lost();
  return backend_ ? s : MoveStatus::kError;
}

void ReopeningPlatform::stop() {
  if (!backend_) return;
  backend_->stop();
  drop_if_lost();
}

Pose ReopeningPlatform::pose() const {
  return backend_ ? backend_->pose() : last_pose_;
}

double ReopeningPlatform::battery_percent() const {
  return backend_ ? backend_->battery_percent() : -1.0;
}

uint32_t ReopeningPlatform::status() const {
  return backend_ ? backend_->status() : static_cast<uint32_t>(kStatusFailed);
}

std::optional<Pose> ReopeningPlatform::true_pose() const {
  return backend_ ? backend_->true_pose() : std::nullopt;
}

std::vector<SensorValue> ReopeningPlatform::sensor_values() const {
  return backend_ ? backend_->sensor_values() : std::vector<SensorValue>{};
}

}  // namespace flotilla::hal
