// SwitchableEndpoint: a LoopbackBus endpoint behind a link the test can take down or fill, behaving as
// SocketCanTransport does: a send on a down link fails with ENETDOWN and loses the transport for good (it
// must be reopened), a full TX queue only refuses the frame.
#pragma once

#include <string>

#include "hal/dronecan/frame_transport.h"
#include "hal/dronecan/loopback_bus.h"

namespace flotilla::hal::dronecan::testing {

/// What the test controls and observes, shared by every endpoint opened on it.
struct SwitchableLink {
  bool down = false;        ///< the interface is down: sends fail and lose the transport
  bool queue_full = false;  ///< the TX queue is full: sends are refused, nothing is lost
  int send_attempts = 0;    ///< sends the platform tried, delivered or not
};

class SwitchableEndpoint final : public FrameTransport {
 public:
  SwitchableEndpoint(LoopbackEndpoint& ep, SwitchableLink& link) : ep_(ep), link_(link) {}
  Status send(const CanFrame& f) override {
    ++link_.send_attempts;
    if (!lost_.empty()) return Status::error(lost_);
    if (link_.down) {
      lost_ = "write to 'loop0' failed: Network is down";
      return Status::error(lost_);
    }
    if (link_.queue_full) return Status::error("write to 'loop0' failed: No buffer space available");
    return ep_.send(f);
  }
  std::optional<CanFrame> receive(int timeout_ms) override {
    if (!lost_.empty() || link_.down) return std::nullopt;
    return ep_.receive(timeout_ms);
  }
  std::string lost_reason() const override { return lost_; }

 private:
  LoopbackEndpoint& ep_;
  SwitchableLink& link_;
  std::string lost_;
};

}  // namespace flotilla::hal::dronecan::testing
