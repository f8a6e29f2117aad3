#include "hal/dronecan/node.h"

#include <string>

namespace flotilla::hal::dronecan {

Result<std::unique_ptr<Node>> Node::create(FrameTransport& transport, int node_id, uint64_t now_us,
                                           std::shared_ptr<NodeContinuity> continuity) {
  if (node_id < 1 || node_id > kMaxNodeId) {
    return Result<std::unique_ptr<Node>>::failure("dronecan.node_id " + std::to_string(node_id) +
                                                  " out of range 1..127");
  }
  if (!continuity) continuity = std::make_shared<NodeContinuity>();
  if (!continuity->start_us) continuity->start_us = now_us;
  return Result<std::unique_ptr<Node>>(
      std::unique_ptr<Node>(new Node(transport, static_cast<uint8_t>(node_id), std::move(continuity))));
}

Node::Node(FrameTransport& transport, uint8_t node_id, std::shared_ptr<NodeContinuity> continuity)
    : transport_(transport), node_id_(node_id), continuity_(std::move(continuity)) {
  reassembler_.set_local_node(node_id);
}

uint32_t Node::uptime_sec(uint64_t now_us) const {
  const uint64_t start_us = continuity_->start_us.value_or(now_us);
  return now_us > start_us ? static_cast<uint32_t>((now_us - start_us) / 1'000'000) : 0;
}

uint8_t Node::next_transfer_id(uint16_t data_type_id) const {
  auto it = continuity_->next_transfer_id.find(data_type_id);
  return it == continuity_->next_transfer_id.end() ? 0 : it->second;
}

Status Node::broadcast(uint16_t data_type_id, uint64_t data_type_signature, std::span<const uint8_t> payload,
                       uint8_t priority) {
  uint8_t& tid = continuity_->next_transfer_id[data_type_id];
  Transfer t;
  t.id.kind = TransferKind::kMessage;
  t.id.priority = priority;
  t.id.data_type_id = data_type_id;
  t.id.source_node = node_id_;
  t.transfer_id = tid;
  t.payload.assign(payload.begin(), payload.end());
  auto frames = split_transfer(t, data_type_signature);
  if (!frames.ok()) return Status::error(frames.error());
  tid = static_cast<uint8_t>((tid + 1) % kTransferIdModulo);
  for (const CanFrame& f : frames.value()) {
    Status s = transport_.send(f);
    if (!s.ok()) {
      ++tx_stats_.send_failures;
      return s;
    }
    ++tx_stats_.frames_sent;
  }
  ++tx_stats_.transfers_sent;
  return Status{};
}

void Node::subscribe(uint16_t data_type_id, uint64_t data_type_signature, Handler handler) {
  reassembler_.accept(TransferKind::kMessage, data_type_id, data_type_signature);
  handlers_[data_type_id] = std::move(handler);
}

size_t Node::spin(uint64_t now_us, int timeout_ms) {
  publish_status_if_due(now_us);
  size_t dispatched = 0;
  int wait_ms = timeout_ms;
  // Bounded so that a flooded bus cannot hold the loop thread: the rest waits for the next spin.
  for (size_t n = 0; n < kMaxFramesPerSpin; ++n) {
    auto frame = transport_.receive(wait_ms);
    if (!frame) break;
    wait_ms = 0;
    auto transfer = reassembler_.push(*frame, now_us);
    if (!transfer) continue;
    auto h = handlers_.find(transfer->id.data_type_id);
    if (h != handlers_.end() && h->second) {
      h->second(*transfer);
      ++dispatched;
    }
  }
  reassembler_.expire(now_us);
  return dispatched;
}

void Node::set_health(NodeStatus::Health health, NodeStatus::Mode mode) {
  status_.health = static_cast<uint8_t>(health & 0x3);
  status_.mode = static_cast<uint8_t>(mode & 0x7);
}

void Node::publish_status_if_due(uint64_t now_us) {
  if (status_sent_ && now_us - last_status_us_ < NodeStatus::kPublishPeriodUs) return;
  status_.uptime_sec = uptime_sec(now_us);
  // A refused frame is counted in tx_stats; the next period tries again.
  (void)publish(status_, /*priority=*/kDefaultPriority);
  // Keep a fixed cadence: advance by whole periods rather than drifting with the caller's jitter.
  if (!status_sent_) {
    last_status_us_ = now_us;
  } else {
    last_status_us_ +=
        (now_us - last_status_us_) / NodeStatus::kPublishPeriodUs * NodeStatus::kPublishPeriodUs;
  }
  status_sent_ = true;
}

}  // namespace flotilla::hal::dronecan
