// The one interface a CAN frame transport implements: SocketCanTransport on Linux, LoopbackBus endpoints in
// tests.
#pragma once

#include <optional>
#include <string>

#include "hal/dronecan/can_id.h"
#include "hal/result.h"
#include "kb/status.h"

namespace flotilla::hal::dronecan {

/// Sends and receives extended CAN frames.
class FrameTransport {
 public:
  FrameTransport() = default;
  FrameTransport(const FrameTransport&) = delete;
  FrameTransport& operator=(const FrameTransport&) = delete;
  virtual ~FrameTransport() = default;

  /// Queues one frame for sending; fails (never blocks) if the device refuses it or its queue is full.
  virtual Status send(const CanFrame& frame) = 0;

  /// Returns the next received frame, waiting at most `timeout_ms` (0 = poll); nullopt if none arrived.
  virtual std::optional<CanFrame> receive(int timeout_ms) = 0;

  /// Why the device is gone (interface down or removed), or empty while it works. A refused frame (TX queue
  /// full) is not a loss. A lost transport does not recover: open a new one.
  virtual std::string lost_reason() const { return {}; }
};

}  // namespace flotilla::hal::dronecan
