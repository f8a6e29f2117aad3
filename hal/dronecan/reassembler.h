// Rebuilds DroneCAN transfers from CAN frames, one session per (kind, data type, source, destination).
//
// Malformed sequences are dropped and counted, never fatal: a continuation frame with no transfer in
// progress, the wrong toggle, the wrong transfer id, a gap longer than the timeout, a non-final frame shorter
// than 8 bytes, a bad CRC, a payload above kMaxTransferPayloadBytes, or a service transfer from node 0. A
// repeated start frame with the transfer id just completed (within the timeout) is a duplicate and is
// dropped.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <tuple>
#include <vector>

#include "hal/dronecan/can_id.h"
#include "hal/dronecan/transfer.h"

namespace flotilla::hal::dronecan {

/// Default gap between frames (and between a transfer and its duplicate) in microseconds; libcanard uses 2 s.
inline constexpr uint64_t kDefaultTransferTimeoutUs = 2'000'000;

/// Counters of what the reassembler saw; every rejected frame increments exactly one error counter.
struct ReassemblerStats {
  uint64_t frames = 0;     ///< frames offered
  uint64_t transfers = 0;  ///< transfers completed and delivered
  uint64_t ignored = 0;    ///< frames of types not accepted or services for another node
  uint64_t malformed =
      0;  ///< empty or short non-final frames, multi-frame anonymous transfers, services from node 0
  uint64_t unexpected_frames = 0;   ///< continuation frames with no transfer in progress
  uint64_t toggle_errors = 0;       ///< toggle bit out of sequence (transfer abandoned)
  uint64_t transfer_id_errors = 0;  ///< continuation frame with another transfer id (frame dropped)
  uint64_t timeouts = 0;            ///< gap between frames above the timeout (transfer abandoned)
  uint64_t crc_errors = 0;          ///< multi-frame transfer whose CRC does not match
  uint64_t oversize = 0;            ///< payload above kMaxTransferPayloadBytes
  uint64_t duplicates = 0;          ///< repeated transfer id just completed
  uint64_t interrupted = 0;         ///< a new start frame abandoned a transfer in progress
};

/// Frame-by-frame transfer reassembly.
class Reassembler {
 public:
  /// @param timeout_us longest allowed gap between frames of one transfer, microseconds.
  explicit Reassembler(uint64_t timeout_us = kDefaultTransferTimeoutUs) : timeout_us_(timeout_us) {}

  /// Accepts transfers of `data_type_id` of `kind`; `data_type_signature` checks their multi-frame CRC.
  void accept(TransferKind kind, uint16_t data_type_id, uint64_t data_type_signature);
  /// Service transfers count only when addressed to `node_id` (0 = accept none).
  void set_local_node(uint8_t node_id) { local_node_ = node_id; }

  /// Offers one frame received at `now_us` (monotonic microseconds); returns a transfer when one completes.
  std::optional<Transfer> push(const CanFrame& frame, uint64_t now_us);

  /// Forgets sessions idle longer than the timeout (a transfer in progress counts as a timeout).
  void expire(uint64_t now_us);

  /// Counters since construction.
  const ReassemblerStats& stats() const { return stats_; }
  /// Sessions currently remembered (in progress or recently completed).
  size_t session_count() const { return sessions_.size(); }

 private:
  struct Session {
    bool in_progress = false;
    bool has_completed = false;
    uint8_t transfer_id = 0;
    uint8_t completed_transfer_id = 0;
    bool next_toggle = false;
    uint64_t start_us = 0;
    uint64_t last_frame_us = 0;
    std::vector<uint8_t> buffer;
  };
  using SessionKey = std::tuple<uint8_t, uint16_t, uint8_t, uint8_t>;  // kind, type, source, destination

  std::optional<Transfer> start(Session& session, const CanId& id, const TailByte& tail, const uint8_t* data,
                                size_t n, uint64_t now_us);
  std::optional<Transfer> finish(Session& session, const CanId& id, uint64_t signature, uint64_t now_us);

  uint64_t timeout_us_;
  uint8_t local_node_ = 0;
  std::map<std::pair<uint8_t, uint16_t>, uint64_t> signatures_;
  std::map<SessionKey, Session> sessions_;
  ReassemblerStats stats_;
};

}  // namespace flotilla::hal::dronecan
