// The daemon's reopening wrapper for backends whose devices may be missing at start or lost later
// (hal=navio2, hal=dronecan): hal::ReopeningPlatform with its lines going to flotillad's log. A missing
// spidev, PWM chip or CAN interface at boot, or one that fails at run time, is a failed status and a reopen
// every `reopen_s`, not a daemon that will not start or stays failed.
#pragma once

#include <memory>
#include <string>

#include "hal/reopening_platform.h"

namespace flotilla::daemon {

/// Wraps `build` in a hal::ReopeningPlatform named `name` that logs through daemon/log.h (warn for failures
/// and losses, info for opens). @param reopen_s seconds between attempts, > 0 (navio2.reopen_s, ...).
std::unique_ptr<hal::ReopeningPlatform> make_retrying_platform(std::string name,
                                                               hal::ReopeningPlatform::Builder build,
                                                               double reopen_s);

}  // namespace flotilla::daemon
