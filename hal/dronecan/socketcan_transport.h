// SocketCanTransport: a Linux SocketCAN raw socket (PF_CAN, SOCK_RAW, CAN_RAW) carrying extended frames.
// Non-blocking: send never waits, receive waits at most its timeout with poll(). An interface taken down
// (ENETDOWN) or removed (ENODEV, then ENXIO: the socket stays bound to the dead ifindex) makes it lost for
// good; a full TX queue (ENOBUFS, EAGAIN: bus-off, no ACK) only refuses that frame.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hal/dronecan/frame_transport.h"
#include "kb/unique_fd.h"

namespace flotilla::hal::dronecan {

/// One kernel acceptance filter: a frame passes when (frame.id & mask) == (id & mask) on the 29 id bits.
struct CanFilter {
  uint32_t id = 0;
  uint32_t mask = 0;
};

/// Counters of a SocketCanTransport.
struct SocketCanStats {
  uint64_t frames_sent = 0;
  uint64_t frames_received = 0;
  uint64_t send_failures = 0;     ///< EAGAIN (TX queue full) or device errors
  uint64_t frames_discarded = 0;  ///< standard-id, RTR or error frames, short reads
  uint64_t receive_errors = 0;    ///< read or poll errors (the interface went down, ...)
};

/// A raw CAN socket bound to one interface (can0, vcan0, ...).
class SocketCanTransport final : public FrameTransport {
 public:
  /// Opens and binds a socket on `interface_name`; with no `filters` every extended data frame passes.
  /// Fails with a message naming the interface and errno text (no SocketCAN in the kernel, no such device,
  /// interface down, ...).
  static Result<std::unique_ptr<SocketCanTransport>> open(const std::string& interface_name,
                                                          const std::vector<CanFilter>& filters = {});

  /// Writes one extended frame; fails without blocking if the TX queue is full, and at once once lost.
  Status send(const CanFrame& frame) override;
  /// Reads the next extended data frame, waiting up to `timeout_ms`; standard/RTR/error frames are skipped.
  /// nullopt at once once lost.
  std::optional<CanFrame> receive(int timeout_ms) override;
  /// The first write, read or poll error that meant the interface is down or gone; empty while it works.
  std::string lost_reason() const override { return lost_; }

  /// Counters since open.
  const SocketCanStats& stats() const { return stats_; }
  /// The interface name given to open.
  const std::string& interface_name() const { return interface_name_; }

 private:
  SocketCanTransport(UniqueFd fd, std::string name) : fd_(std::move(fd)), interface_name_(std::move(name)) {}
  void lose(int err, const char* what);

  UniqueFd fd_;
  std::string interface_name_;
  SocketCanStats stats_;
  std::string lost_;
};

}  // namespace flotilla::hal::dronecan
