#include "daemon/retrying_platform.h"

#include <utility>

#include "daemon/log.h"

namespace flotilla::daemon {

std::unique_ptr<hal::ReopeningPlatform> make_retrying_platform(std::string name,
                                                               hal::ReopeningPlatform::Builder build,
                                                               double reopen_s) {
  auto to_log = [](hal::ReopeningPlatform::LogLevel level, const std::string& line) {
    if (level == hal::ReopeningPlatform::LogLevel::kWarn) {
      log_warn(line);
    } else {
      log_info(line);
    }
  };
  return std::make_unique<hal::ReopeningPlatform>(std::move(name), std::move(build), reopen_s, to_log);
}

}  // namespace flotilla::daemon
