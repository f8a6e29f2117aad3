#include "hal/dronecan/reassembler.h"

#include <gtest/gtest.h>

#include <numeric>

namespace flotilla::hal::dronecan {
namespace {

constexpr uint16_t kType = 1063;
constexpr uint64_t kSig = 0xCA41E7000F37435Full;

class ReassemblerTest : public ::testing::Test {
 protected:
  ReassemblerTest() { rx.accept(TransferKind::kMessage, kType, kSig); }

  static std::vector<CanFrame> frames(size_t payload_bytes, uint8_t tid, uint8_t source = 7) {
    Transfer t;
    t.id = CanId{TransferKind::kMessage, 16, kType, source, 0, 0};
    t.transfer_id = tid;
    t.payload.resize(payload_bytes);
    std::iota(t.payload.begin(), t.payload.end(), uint8_t{10});
    auto r = split_transfer(t, kSig);
    EXPECT_TRUE(r.ok()) << r.error();
    return r.value();
  }

  std::optional<Transfer> push_all(const std::vector<CanFrame>& fs, uint64_t t0 = 1000, uint64_t step = 100) {
    std::optional<Transfer> out;
    for (size_t i = 0; i < fs.size(); ++i) {
      auto r = rx.push(fs[i], t0 + i * step);
      if (r) out = r;
    }
    return out;
  }

  Reassembler rx;
};

// Tests that a single-frame transfer is delivered with its source, type and transfer id.
TEST_F(ReassemblerTest, DeliversSingleFrame) {
  auto t = push_all(frames(5, 3));
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->payload.size(), 5u);
  EXPECT_EQ(t->id.source_node, 7);
  EXPECT_EQ(t->transfer_id, 3);
  EXPECT_EQ(rx.stats().transfers, 1u);
}

// Tests that a multi-frame transfer is delivered without its CRC and with the payload intact.
TEST_F(ReassemblerTest, DeliversMultiFrame) {
  auto t = push_all(frames(100, 4));
  ASSERT_TRUE(t.has_value());
  ASSERT_EQ(t->payload.size(), 100u);
  EXPECT_EQ(t->payload[0], 10);
  EXPECT_EQ(t->payload[99], 109);
  EXPECT_EQ(t->timestamp_us, 1000u);
}

// Tests that a corrupted payload byte is caught by the transfer CRC and counted.
TEST_F(ReassemblerTest, RejectsBadCrc) {
  auto fs = frames(20, 1);
  fs[1].data[0] ^= 0x01;
  EXPECT_FALSE(push_all(fs).has_value());
  EXPECT_EQ(rx.stats().crc_errors, 1u);
}

// Tests that a lost middle frame shows up as a toggle error and the transfer is dropped.
TEST_F(ReassemblerTest, RejectsMissingFrameByToggle) {
  auto fs = frames(30, 1);
  fs.erase(fs.begin() + 1);
  EXPECT_FALSE(push_all(fs).has_value());
  EXPECT_EQ(rx.stats().toggle_errors, 1u);
}

// Tests that a gap above the timeout abandons the transfer.
TEST_F(ReassemblerTest, AbandonsAfterTimeout) {
  auto fs = frames(20, 1);
  EXPECT_FALSE(rx.push(fs[0], 0));
  EXPECT_FALSE(rx.push(fs[1], kDefaultTransferTimeoutUs + 1));
  EXPECT_FALSE(rx.push(fs[2], kDefaultTransferTimeoutUs + 2));
  EXPECT_EQ(rx.stats().timeouts, 1u);
  EXPECT_EQ(rx.stats().transfers, 0u);
}

// Tests that a continuation frame with no transfer in progress is counted and dropped.
TEST_F(ReassemblerTest, CountsOrphanContinuation) {
  auto fs = frames(20, 1);
  EXPECT_FALSE(rx.push(fs[1], 10));
  EXPECT_EQ(rx.stats().unexpected_frames, 1u);
}

// Tests that a continuation frame carrying another transfer id is dropped.
TEST_F(ReassemblerTest, RejectsForeignTransferId) {
  auto fs = frames(20, 1);
  auto other = frames(20, 2);
  EXPECT_FALSE(rx.push(fs[0], 10));
  EXPECT_FALSE(rx.push(other[1], 20));
  EXPECT_EQ(rx.stats().transfer_id_errors, 1u);
}

// Tests that a non-final frame shorter than 8 bytes is malformed.
TEST_F(ReassemblerTest, RejectsShortNonFinalFrame) {
  auto fs = frames(20, 1);
  fs[0].data[5] = fs[0].data[7];
  fs[0].length = 6;
  EXPECT_FALSE(rx.push(fs[0], 10));
  EXPECT_EQ(rx.stats().malformed, 1u);
}

// Tests that the same transfer received twice in a row is delivered once.
TEST_F(ReassemblerTest, DropsDuplicateTransfer) {
  auto fs = frames(4, 6);
  EXPECT_TRUE(rx.push(fs[0], 10).has_value());
  EXPECT_FALSE(rx.push(fs[0], 20).has_value());
  EXPECT_EQ(rx.stats().duplicates, 1u);
}

// Tests that transfers interleaved from two sources are both reassembled.
TEST_F(ReassemblerTest, SeparatesSources) {
  auto a = frames(20, 1, 5);
  auto b = frames(20, 1, 6);
  int done = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    done += rx.push(a[i], 10 * i).has_value();
    done += rx.push(b[i], 10 * i + 5).has_value();
  }
  EXPECT_EQ(done, 2);
}

// Tests that frames of types nobody accepted are ignored, not counted as errors.
TEST_F(ReassemblerTest, IgnoresUnacceptedTypes) {
  CanFrame f;
  f.id = (16u << 24) | (341u << 8) | 9u;
  f.length = 1;
  f.data[0] = 0xC0;
  EXPECT_FALSE(rx.push(f, 0));
  EXPECT_EQ(rx.stats().ignored, 1u);
}

// Tests that service requests addressed to another node are ignored.
TEST_F(ReassemblerTest, IgnoresServicesForOtherNodes) {
  rx.accept(TransferKind::kServiceRequest, 1, 0xEE468A8121C46A9Eull);
  rx.set_local_node(10);
  CanFrame f;
  f.id = encode_can_id(CanId{TransferKind::kServiceRequest, 30, 1, 3, 11, 0}).value();
  f.length = 1;
  f.data[0] = 0xC0;
  EXPECT_FALSE(rx.push(f, 0));
  f.id = encode_can_id(CanId{TransferKind::kServiceRequest, 30, 1, 3, 10, 0}).value();
  EXPECT_TRUE(rx.push(f, 0).has_value());
  EXPECT_EQ(rx.stats().ignored, 1u);
}

// Tests that a service request from node 0 (anonymous) is malformed, not delivered: no node could be
// answered, and re-splitting such a transfer fails (fuzz_dronecan_reassembler's round-trip invariant).
TEST_F(ReassemblerTest, RejectsServiceFromAnonymousNode) {
  rx.accept(TransferKind::kServiceRequest, 1, 0xEE468A8121C46A9Eull);
  rx.set_local_node(10);
  CanFrame f;
  f.id = (16u << 24) | (1u << 16) | (1u << 15) | (10u << 8) | (1u << 7) | 0u;  // request 1 to 10 from 0
  f.length = 2;
  f.data[0] = 0x55;
  f.data[1] = 0xC0;
  EXPECT_FALSE(rx.push(f, 0).has_value());
  EXPECT_EQ(rx.stats().malformed, 1u);
  EXPECT_EQ(rx.stats().transfers, 0u);
}

// Tests that expire forgets idle sessions and counts an abandoned one as a timeout.
TEST_F(ReassemblerTest, ExpireForgetsIdleSessions) {
  auto fs = frames(20, 1);
  EXPECT_FALSE(rx.push(fs[0], 0));
  EXPECT_EQ(rx.session_count(), 1u);
  rx.expire(kDefaultTransferTimeoutUs + 1);
  EXPECT_EQ(rx.session_count(), 0u);
  EXPECT_EQ(rx.stats().timeouts, 1u);
}

}  // namespace
}  // namespace flotilla::hal::dronecan
