#include "hal/dronecan/reassembler.h"

#include "hal/dronecan/transfer_crc.h"

namespace flotilla::hal::dronecan {

void Reassembler::accept(TransferKind kind, uint16_t data_type_id, uint64_t data_type_signature) {
  signatures_[{static_cast<uint8_t>(kind), data_type_id}] = data_type_signature;
}

std::optional<Transfer> Reassembler::push(const CanFrame& frame, uint64_t now_us) {
  ++stats_.frames;
  if (frame.length == 0 || frame.length > kCanMaxDataBytes) {
    ++stats_.malformed;
    return std::nullopt;
  }
  const CanId id = decode_can_id(frame.id);
  const auto sig = signatures_.find({static_cast<uint8_t>(id.kind), id.data_type_id});
  const bool for_us =
      id.kind == TransferKind::kMessage || (local_node_ != 0 && id.destination_node == local_node_);
  if (sig == signatures_.end() || !for_us) {
    ++stats_.ignored;
    return std::nullopt;
  }
  const TailByte tail = TailByte::unpack(frame.data[frame.length - 1]);
  const size_t n = frame.length - 1u;
  if (!tail.end_of_transfer && frame.length != kCanMaxDataBytes) {  // only the last frame may be short
    ++stats_.malformed;
    return std::nullopt;
  }
  if (id.source_node == 0 && !(tail.start_of_transfer && tail.end_of_transfer)) {
    ++stats_.malformed;  // anonymous transfers are single-frame by definition
    return std::nullopt;
  }
  if (id.source_node == 0 && id.kind != TransferKind::kMessage) {
    ++stats_.malformed;  // an anonymous node cannot use services: there is no node to answer
    return std::nullopt;
  }
  Session& session = sessions_[SessionKey{static_cast<uint8_t>(id.kind), id.data_type_id, id.source_node,
                                          id.destination_node}];
  if (tail.start_of_transfer) {
    return start(session, id, tail, frame.data.data(), n, now_us);
  }
  if (!session.in_progress) {
    ++stats_.unexpected_frames;
    return std::nullopt;
  }
  if (now_us - session.last_frame_us > timeout_us_) {
    ++stats_.timeouts;
    session.in_progress = false;
    return std::nullopt;
  }
  if (tail.transfer_id != session.transfer_id) {
    ++stats_.transfer_id_errors;
    return std::nullopt;
  }
  if (tail.toggle != session.next_toggle) {
    ++stats_.toggle_errors;
    session.in_progress = false;
    return std::nullopt;
  }
  if (session.buffer.size() + n > kMaxTransferPayloadBytes + 2) {
    ++stats_.oversize;
    session.in_progress = false;
    return std::nullopt;
  }
  session.buffer.insert(session.buffer.end(), frame.data.begin(),
                        frame.data.begin() + static_cast<std::ptrdiff_t>(n));
  session.next_toggle = !session.next_toggle;
  session.last_frame_us = now_us;
  if (!tail.end_of_transfer) return std::nullopt;
  return finish(session, id, sig->second, now_us);
}

std::optional<Transfer> Reassembler::start(Session& session, const CanId& id, const TailByte& tail,
                                           const uint8_t* data, size_t n, uint64_t now_us) {
  if (tail.toggle) {  // the first frame of a transfer always has toggle 0
    ++stats_.toggle_errors;
    session.in_progress = false;
    return std::nullopt;
  }
  const bool recent = session.has_completed && now_us - session.last_frame_us <= timeout_us_;
  if (!session.in_progress && recent && tail.transfer_id == session.completed_transfer_id) {
    ++stats_.duplicates;
    return std::nullopt;
  }
  if (session.in_progress) ++stats_.interrupted;
  session.in_progress = true;
  session.transfer_id = tail.transfer_id;
  session.next_toggle = true;
  session.start_us = now_us;
  session.last_frame_us = now_us;
  session.buffer.assign(data, data + n);
  if (!tail.end_of_transfer) return std::nullopt;
  // Single-frame transfer: no CRC.
  session.in_progress = false;
  session.has_completed = true;
  session.completed_transfer_id = tail.transfer_id;
  ++stats_.transfers;
  Transfer t;
  t.id = id;
  t.transfer_id = tail.transfer_id;
  t.payload = std::move(session.buffer);
  t.timestamp_us = now_us;
  session.buffer.clear();
  return t;
}

std::optional<Transfer> Reassembler::finish(Session& session, const CanId& id, uint64_t signature,
                                            uint64_t now_us) {
  (void)now_us;
  session.in_progress = false;
  if (session.buffer.size() < 2) {
    ++stats_.malformed;
    return std::nullopt;
  }
  const uint16_t wire_crc = static_cast<uint16_t>(session.buffer[0] | (session.buffer[1] << 8));
  TransferCrc crc = TransferCrc::seeded(signature);
  crc.add(std::span<const uint8_t>(session.buffer).subspan(2));
  if (crc.value() != wire_crc) {
    ++stats_.crc_errors;
    return std::nullopt;
  }
  session.has_completed = true;
  session.completed_transfer_id = session.transfer_id;
  ++stats_.transfers;
  Transfer t;
  t.id = id;
  t.transfer_id = session.transfer_id;
  t.payload.assign(session.buffer.begin() + 2, session.buffer.end());
  t.timestamp_us = session.start_us;
  session.buffer.clear();
  return t;
}

void Reassembler::expire(uint64_t now_us) {
  for (auto it = sessions_.begin(); it != sessions_.end();) {
    if (now_us - it->second.last_frame_us > timeout_us_) {
      if (it->second.in_progress) ++stats_.timeouts;
      it = sessions_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace flotilla::hal::dronecan
