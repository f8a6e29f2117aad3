// UbloxReceiver: what Navio2Platform needs of a u-blox receiver, whatever the port: UbloxSpi (the Navio2's
// own M8N on /dev/spidev0.0) or UbloxSerial (a receiver on a UART, e.g. /dev/ttyAMA0). Selected by
// navio2.gps.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "hal/navio2/ubx.h"
#include "kb/status.h"

namespace flotilla::hal::navio2 {

/// A u-blox receiver read without blocking from the loop thread.
class UbloxReceiver {
 public:
  UbloxReceiver() = default;
  UbloxReceiver(const UbloxReceiver&) = delete;
  UbloxReceiver& operator=(const UbloxReceiver&) = delete;
  virtual ~UbloxReceiver() = default;

  /// Asks the receiver to output NAV-PVT on every solution on this port (CFG-MSG). Fails if the port does.
  virtual Status enable_nav_pvt() = 0;
  /// Reads what the receiver has sent, bounded per call; returns true if a new NAV-PVT arrived. A failing
  /// port is counted in port_failures() and named in last_error().
  virtual bool poll() = 0;
  /// The latest NAV-PVT solution.
  virtual const std::optional<NavPvt>& latest() const = 0;
  /// Port transfers or reads that failed (the device is gone or broken).
  virtual uint64_t port_failures() const = 0;
  /// The message of the last port failure; empty if none failed.
  virtual const std::string& last_error() const = 0;
};

}  // namespace flotilla::hal::navio2
