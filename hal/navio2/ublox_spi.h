// UbloxSpi: the u-blox M8N on SPI (Navio2: /dev/spidev0.0). The receiver shifts out its message stream
// while the host clocks; with nothing to send it returns 0xFF. Reads are full-duplex transfers of 0xFF,
// and bytes received while sending a command are parsed too, so none are lost.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include <memory>

#include "hal/navio2/spi_device.h"
#include "hal/navio2/ublox_receiver.h"
#include "hal/navio2/ubx.h"

namespace flotilla::hal::navio2 {

/// Counters of the read loop.
struct UbloxSpiStats {
  uint64_t transfers = 0;
  uint64_t transfer_failures = 0;
  uint64_t nav_pvt = 0;         ///< NAV-PVT solutions decoded
  uint64_t other_messages = 0;  ///< valid frames of other classes (ACKs, ...)
};

/// Read loop for a u-blox receiver on SPI.
class UbloxSpi final : public UbloxReceiver {
 public:
  /// Bytes per SPI transfer.
  static constexpr size_t kChunkBytes = 64;
  /// Most chunks read per poll(), bounding its time on the bus (8 x 64 bytes at 5 MHz is about 0.8 ms).
  static constexpr size_t kMaxChunksPerPoll = 8;

  /// Uses `spi` (which must outlive this object).
  explicit UbloxSpi(SpiTransport& spi) : spi_(spi) {}
  /// Owns `spi` (not null).
  explicit UbloxSpi(std::unique_ptr<SpiTransport> spi) : owned_(std::move(spi)), spi_(*owned_) {}

  /// Asks the receiver to output NAV-PVT on every solution (CFG-MSG on the SPI port).
  Status enable_nav_pvt() override;

  /// Reads until the receiver idles (a chunk of all 0xFF) or kMaxChunksPerPoll chunks; returns true if a new
  /// NAV-PVT arrived. Transfer failures are counted and end the poll.
  bool poll() override;

  /// Writes a serialised UBX frame, parsing the bytes that come back.
  Status send(std::span<const uint8_t> frame);

  /// The latest NAV-PVT solution.
  const std::optional<NavPvt>& latest() const override { return latest_; }
  /// Failed transfers (stats().transfer_failures).
  uint64_t port_failures() const override { return stats_.transfer_failures; }
  /// Read loop counters.
  const UbloxSpiStats& stats() const { return stats_; }
  /// Framing counters.
  const UbxParserStats& parser_stats() const { return parser_.stats(); }
  /// The message of the last failed transfer; empty if none failed.
  const std::string& last_error() const override { return last_error_; }

 private:
  bool drain_frames();
  std::unique_ptr<SpiTransport> owned_;  // null when the caller owns the transport
  SpiTransport& spi_;
  UbxParser parser_;
  std::optional<NavPvt> latest_;
  UbloxSpiStats stats_;
  std::string last_error_;
};

}  // namespace flotilla::hal::navio2
