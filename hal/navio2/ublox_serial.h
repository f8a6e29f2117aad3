// UbloxSerial: a u-blox receiver on a UART (navio2.gps=uart; e.g. an external module on the Navio2's UART
// port, /dev/ttyAMA0). The port is the raw non-blocking tty of hal/platypus/serial_port.h; each poll() reads
// what is waiting without waiting for more and feeds the UBX parser (NMEA text in between is skipped).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "hal/navio2/ublox_receiver.h"
#include "hal/navio2/ubx.h"
#include "hal/platypus/serial_port.h"

namespace flotilla::hal::navio2 {

/// Counters of the read loop.
struct UbloxSerialStats {
  uint64_t bytes = 0;
  uint64_t port_failures = 0;   ///< reads or writes that failed (hung up, unplugged)
  uint64_t nav_pvt = 0;         ///< NAV-PVT solutions decoded
  uint64_t other_messages = 0;  ///< valid frames of other classes (ACKs, ...)
};

/// Read loop for a u-blox receiver on a serial port.
class UbloxSerial final : public UbloxReceiver {
 public:
  /// Bytes per read.
  static constexpr size_t kReadBytes = 512;
  /// Most reads per poll(): 8 x 512 bytes is 0.36 s of a 115200 baud line, several ticks' worth.
  static constexpr size_t kMaxReadsPerPoll = 8;

  /// Takes the open port (platypus::SerialPort::open(navio2.gps_uart, navio2.gps_baud)).
  explicit UbloxSerial(std::unique_ptr<platypus::SerialPort> port) : port_(std::move(port)) {}

  /// Writes CFG-MSG for NAV-PVT on this port, without waiting for room (the output buffer is empty at open).
  Status enable_nav_pvt() override;
  /// Reads until nothing is waiting or kMaxReadsPerPoll reads; never waits. A read error (the device hung up)
  /// is counted and ends the poll.
  bool poll() override;
  /// Writes a serialised UBX frame without waiting for room.
  Status send(std::span<const uint8_t> frame);

  const std::optional<NavPvt>& latest() const override { return latest_; }
  uint64_t port_failures() const override { return stats_.port_failures; }
  const std::string& last_error() const override { return last_error_; }
  /// Read loop counters.
  const UbloxSerialStats& stats() const { return stats_; }
  /// Framing counters.
  const UbxParserStats& parser_stats() const { return parser_.stats(); }

 private:
  std::unique_ptr<platypus::SerialPort> port_;
  UbxParser parser_;
  std::optional<NavPvt> latest_;
  UbloxSerialStats stats_;
  std::string last_error_;
};

}  // namespace flotilla::hal::navio2
