// Node: one DroneCAN node on a FrameTransport: sends broadcasts with per-type transfer ids, reassembles and
// dispatches received transfers, and publishes its NodeStatus heartbeat at 1 Hz.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "hal/dronecan/frame_transport.h"
#include "hal/dronecan/node_status.h"
#include "hal/dronecan/reassembler.h"
#include "hal/dronecan/transfer.h"

namespace flotilla::hal::dronecan {

/// Counters of the sending side.
struct NodeTxStats {
  uint64_t transfers_sent = 0;
  uint64_t frames_sent = 0;
  uint64_t send_failures = 0;  ///< transfers of which at least one frame was refused
};

/// What a node keeps across a rebuild of its backend (a new transport after a lost CAN interface): the
/// instant its uptime counts from and the next transfer id of each data type. Without it a rebuilt node would
/// restart its NodeStatus uptime at 0 (peers take that for a reboot) and its transfer ids at 0 (receivers may
/// drop them as duplicates of the last ones they saw).
struct NodeContinuity {
  std::optional<uint64_t> start_us;              ///< uptime origin, microseconds; set by the first node
  std::map<uint16_t, uint8_t> next_transfer_id;  ///< per data type id, 0..31
};

/// A DroneCAN node with a fixed node id. Not thread-safe: call from one thread (the HAL's I/O thread).
class Node {
 public:
  /// Most frames one spin() handles (about 0.5 s of a saturated 1 Mbit/s bus).
  static constexpr size_t kMaxFramesPerSpin = 4096;

  /// Called with each completed transfer of a subscribed type.
  using Handler = std::function<void(const Transfer&)>;

  /// Creates a node on `transport` (which must outlive it) with `node_id`; `now_us` starts its uptime unless
  /// `continuity` already has an origin. The node reads and advances `continuity` (its uptime origin and
  /// transfer ids), so a node created later on the same object continues where this one stopped; null means a
  /// fresh one of its own. Fails if node_id is outside 1..127 ("dronecan.node_id 0 out of range 1..127").
  static Result<std::unique_ptr<Node>> create(FrameTransport& transport, int node_id, uint64_t now_us,
                                              std::shared_ptr<NodeContinuity> continuity = nullptr);

  /// Broadcasts a serialised message of `data_type_id`; the transfer id counts per data type.
  Status broadcast(uint16_t data_type_id, uint64_t data_type_signature, std::span<const uint8_t> payload,
                   uint8_t priority = kDefaultPriority);

  /// Encodes and broadcasts any message type with kDataTypeId, kSignature and an encode() overload.
  template <typename Message>
  Status publish(const Message& msg, uint8_t priority = kDefaultPriority) {
    auto bytes = encode(msg);
    if (!bytes.ok()) return Status::error(bytes.error());
    return broadcast(Message::kDataTypeId, Message::kSignature, bytes.value(), priority);
  }

  /// Delivers received broadcasts of `data_type_id` to `handler` (replaces an earlier handler for that type).
  void subscribe(uint16_t data_type_id, uint64_t data_type_signature, Handler handler);

  /// Receives the frames that arrive within `timeout_ms` (then drains without waiting, at most
  /// kMaxFramesPerSpin), dispatches the
  /// completed transfers, and publishes NodeStatus if a period has passed. @return transfers dispatched.
  size_t spin(uint64_t now_us, int timeout_ms);

  /// Sets the health and mode reported from the next NodeStatus on (values are masked to their widths).
  void set_health(NodeStatus::Health health, NodeStatus::Mode mode);

  /// Seconds since the uptime origin at `now_us` (what NodeStatus reports).
  uint32_t uptime_sec(uint64_t now_us) const;
  /// The transfer id the next broadcast of `data_type_id` will carry.
  uint8_t next_transfer_id(uint16_t data_type_id) const;

  /// This node's id.
  uint8_t node_id() const { return node_id_; }
  /// Reception counters.
  const ReassemblerStats& rx_stats() const { return reassembler_.stats(); }
  /// Sending counters.
  const NodeTxStats& tx_stats() const { return tx_stats_; }

 private:
  Node(FrameTransport& transport, uint8_t node_id, std::shared_ptr<NodeContinuity> continuity);
  void publish_status_if_due(uint64_t now_us);

  FrameTransport& transport_;
  uint8_t node_id_;
  std::shared_ptr<NodeContinuity> continuity_;  // never null; start_us is set
  bool status_sent_ = false;
  uint64_t last_status_us_ = 0;
  NodeStatus status_;
  Reassembler reassembler_;
  std::map<uint16_t, Handler> handlers_;
  NodeTxStats tx_stats_;
};

}  // namespace flotilla::hal::dronecan
