// Feeds arbitrary CAN frames to the DroneCAN transfer reassembler (Reassembler::push, as DroneCanNode reads
// SocketCAN). Each frame is 4 bytes of id, a length byte (values above 8 included), 8 data bytes and a byte
// of time step. When the first byte's bit 0 is set, a well-formed transfer (payload, type and ids from the
// input) is split into frames and pushed first, so multi-frame transfers with a valid CRC are reached.
// Invariants: every CAN id but a service one naming node 0 decodes and re-encodes to itself; the generated
// transfer arrives exactly once and intact; every delivered transfer is of an accepted type, addressed to us
// if a service, at most kMaxTransferPayloadBytes, and when split again and fed to a fresh reassembler arrives
// as the same payload; each frame moves at most one counter besides `frames`.
#include <cstdint>
#include <vector>

#include "fuzz/fuzz_input.h"
#include "hal/dronecan/actuator_array_command.h"
#include "hal/dronecan/can_id.h"
#include "hal/dronecan/esc_raw_command.h"
#include "hal/dronecan/esc_status.h"
#include "hal/dronecan/gnss_fix2.h"
#include "hal/dronecan/node_status.h"
#include "hal/dronecan/reassembler.h"
#include "hal/dronecan/transfer.h"

namespace {

using namespace flotilla::hal::dronecan;

constexpr uint8_t kLocalNode = 10;

struct AcceptedType {
  TransferKind kind;
  uint16_t id;
  uint64_t signature;
};

constexpr AcceptedType kTypes[] = {
    {TransferKind::kMessage, NodeStatus::kDataTypeId, NodeStatus::kSignature},
    {TransferKind::kMessage, EscStatus::kDataTypeId, EscStatus::kSignature},
    {TransferKind::kMessage, GnssFix2::kDataTypeId, GnssFix2::kSignature},
    {TransferKind::kMessage, EscRawCommand::kDataTypeId, EscRawCommand::kSignature},
    {TransferKind::kMessage, ActuatorArrayCommand::kDataTypeId, ActuatorArrayCommand::kSignature},
    {TransferKind::kServiceRequest, 1, 0xEE468A8121C46A9Eull},  // GetNodeInfo
};

const AcceptedType* accepted(const CanId& id) {
  for (const AcceptedType& t : kTypes) {
    if (t.kind == id.kind && t.id == id.data_type_id) return &t;
  }
  return nullptr;
}

Reassembler make_reassembler() {
  Reassembler r;
  for (const AcceptedType& t : kTypes) r.accept(t.kind, t.id, t.signature);
  r.set_local_node(kLocalNode);
  return r;
}

uint64_t counter_sum(const ReassemblerStats& s) {
  return s.transfers + s.ignored + s.malformed + s.unexpected_frames + s.toggle_errors +
         s.transfer_id_errors + s.timeouts + s.crc_errors + s.oversize + s.duplicates;
}

void check_delivered(const Transfer& t) {
  const AcceptedType* type = accepted(t.id);
  FLOTILLA_FUZZ_CHECK(type != nullptr);
  if (t.id.kind != TransferKind::kMessage) FLOTILLA_FUZZ_CHECK(t.id.destination_node == kLocalNode);
  FLOTILLA_FUZZ_CHECK(t.payload.size() <= kMaxTransferPayloadBytes);
  FLOTILLA_FUZZ_CHECK(t.transfer_id < kTransferIdModulo);
  const auto frames = split_transfer(t, type->signature);
  FLOTILLA_FUZZ_CHECK(frames.ok());
  Reassembler fresh = make_reassembler();
  std::vector<Transfer> got;
  for (const CanFrame& f : frames.value()) {
    if (auto x = fresh.push(f, 1000)) got.push_back(std::move(*x));
  }
  FLOTILLA_FUZZ_CHECK(got.size() == 1 && got[0].payload == t.payload && got[0].id == t.id);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  flotilla::fuzz::FuzzInput in(data, size);
  const uint8_t control = in.take_byte();
  Reassembler r = make_reassembler();
  uint64_t now_us = 1'000'000;

  if (control & 1u) {
    const AcceptedType& type = kTypes[in.take_byte() % std::size(kTypes)];
    Transfer t;
    t.id.kind = type.kind;
    t.id.data_type_id = type.id;
    t.id.priority = static_cast<uint8_t>(in.take_byte() % (kMaxPriority + 1));
    t.id.source_node = static_cast<uint8_t>(1 + in.take_byte() % kMaxNodeId);
    if (type.kind != TransferKind::kMessage) t.id.destination_node = kLocalNode;
    t.transfer_id = static_cast<uint8_t>(in.take_byte() % kTransferIdModulo);
    const size_t length = in.take_uint(2) % (kMaxTransferPayloadBytes + 1);
    const auto payload = in.take_bytes(length);
    t.payload.assign(payload.begin(), payload.end());
    const auto frames = split_transfer(t, type.signature);
    FLOTILLA_FUZZ_CHECK(frames.ok());
    size_t delivered = 0;
    for (const CanFrame& f : frames.value()) {
      if (auto x = r.push(f, now_us += 100)) {
        ++delivered;
        FLOTILLA_FUZZ_CHECK(x->payload == t.payload && x->id == t.id && x->transfer_id == t.transfer_id);
      }
    }
    FLOTILLA_FUZZ_CHECK(delivered == 1);
  }

  while (in.remaining() >= 14) {
    CanFrame f;
    f.id = static_cast<uint32_t>(in.take_uint(4)) & kCanExtendedIdMask;
    f.length = static_cast<uint8_t>(in.take_byte() % 10);
    const auto bytes = in.take_bytes(kCanMaxDataBytes);
    std::copy(bytes.begin(), bytes.end(), f.data.begin());
    const uint8_t step = in.take_byte();
    // Mostly small steps; 255 jumps past the transfer timeout.
    now_us += step == 255 ? kDefaultTransferTimeoutUs + 1 : step * 100u;

    const CanId decoded = decode_can_id(f.id);
    const auto id = encode_can_id(decoded);
    if (id.ok()) {
      FLOTILLA_FUZZ_CHECK(id.value() == f.id);
    } else {  // only a service id naming node 0 has no valid encoding
      FLOTILLA_FUZZ_CHECK(decoded.kind != TransferKind::kMessage &&
                          (decoded.source_node == 0 || decoded.destination_node == 0));
    }

    const uint64_t before = counter_sum(r.stats());
    const uint64_t interrupted_before = r.stats().interrupted;
    const auto t = r.push(f, now_us);
    const uint64_t moved = counter_sum(r.stats()) - before;
    // A start frame that interrupts a transfer also counts as `interrupted` (not in counter_sum).
    FLOTILLA_FUZZ_CHECK(moved <= 1);
    FLOTILLA_FUZZ_CHECK(r.stats().interrupted - interrupted_before <= 1);
    if (t) check_delivered(*t);
    if (step == 254) r.expire(now_us);
  }
  return 0;
}
