#include "kb/codec.h"

#include <gtest/gtest.h>

#include <random>

namespace flotilla::kb {
namespace {

std::vector<Record> sample_records() {
  return {
      Record{"agent.boat1.battery", int64_t{-7}, {1, 2}},
      Record{"agent.boat1.location", std::vector<double>{1.5, -2.25, 0.0}, {3, 4}},
      Record{"agent.boat1.algorithm", std::string("line"), {5, 6}},
      Record{"swarm.ids", std::vector<int64_t>{1, 2, 3, -4}, {7, 8}},
      Record{"x", 3.14159, {UINT64_MAX, UINT64_MAX}},
      Record{"empty", std::string(), {9, 10}},
  };
}

// Tests that records of every type survive encode then decode unchanged.
TEST(Codec, RoundTripsEveryType) {
  auto records = sample_records();
  auto bytes = encode_records(records);
  size_t expected = 0;
  for (const auto& r : records) expected += encoded_size(r);
  EXPECT_EQ(bytes.size(), expected);
  std::vector<Record> out;
  ASSERT_TRUE(decode_records(bytes, static_cast<uint32_t>(records.size()), LocalKeys::kReject, out).ok());
  EXPECT_EQ(out, records);
}

// Tests the documented little-endian layout of one record byte by byte.
TEST(Codec, LayoutIsLittleEndianAsDocumented) {
  auto bytes = encode_records(std::vector<Record>{Record{"k", int64_t{0x0102}, {3, 4}}});
  const std::vector<uint8_t> expected = {
      1,    'k',  1,                 // key length, key, type int64
      3,    0,    0, 0, 0, 0, 0, 0,  // clock
      4,    0,    0, 0, 0, 0, 0, 0,  // writer
      0x02, 0x01, 0, 0, 0, 0, 0, 0,  // value
  };
  EXPECT_EQ(bytes, expected);
}

// Tests that the smallest records (1-byte key, empty string or array) take 23 bytes and that a record count
// at that bound is accepted, one past it refused before decoding.
TEST(Codec, SmallestRecordsAre23Bytes) {
  const std::vector<Record> smallest = {
      Record{"s", std::string(), {1, 1}},
      Record{"i", std::vector<int64_t>{}, {2, 1}},
      Record{"d", std::vector<double>{}, {3, 1}},
  };
  auto bytes = encode_records(smallest);
  ASSERT_EQ(bytes.size(), 3u * 23u);
  std::vector<Record> out;
  ASSERT_TRUE(decode_records(bytes, 3, LocalKeys::kReject, out).ok());
  EXPECT_EQ(out, smallest);
  out.clear();
  EXPECT_NE(decode_records(bytes, 4, LocalKeys::kReject, out).message().find("record count 4"),
            std::string::npos);
  EXPECT_TRUE(out.empty());
}

// Tests that every truncation of a valid encoding is rejected and leaves the output untouched.
TEST(Codec, RejectsEveryTruncation) {
  auto records = sample_records();
  auto bytes = encode_records(records);
  for (size_t n = 0; n < bytes.size(); ++n) {
    std::vector<Record> out = {Record{"keep", int64_t{1}, {1, 1}}};
    Status s = decode_records(std::span(bytes.data(), n), static_cast<uint32_t>(records.size()),
                              LocalKeys::kReject, out);
    EXPECT_FALSE(s.ok()) << "length " << n;
    ASSERT_EQ(out.size(), 1u);
  }
}

// Tests that trailing bytes, lying counts and oversized arrays are rejected without allocating.
TEST(Codec, RejectsOversizedAndLyingInput) {
  auto bytes = encode_records(sample_records());
  std::vector<Record> out;
  bytes.push_back(0);
  EXPECT_NE(decode_records(bytes, 6, LocalKeys::kReject, out).message().find("trailing"), std::string::npos);
  EXPECT_NE(decode_records(bytes, 4000000000u, LocalKeys::kReject, out).message().find("record count"),
            std::string::npos);
  // An array claiming 2^31 elements in a 40-byte input.
  std::vector<uint8_t> hostile = {1, 'a', 5, 1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x80};
  Status s = decode_records(hostile, 1, LocalKeys::kReject, out);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("array count"), std::string::npos) << s.message();
}

// Tests that unknown types, zero clocks, bad keys and local keys are named in the error.
TEST(Codec, RejectsInvalidFields) {
  std::vector<Record> out;
  auto one = [](uint8_t type, uint8_t clock, std::string key) {
    std::vector<uint8_t> b = {static_cast<uint8_t>(key.size())};
    b.insert(b.end(), key.begin(), key.end());
    b.push_back(type);
    b.push_back(clock);
    b.insert(b.end(), 7, 0);
    b.push_back(1);
    b.insert(b.end(), 7, 0);
    b.insert(b.end(), 8, 0);
    return b;
  };
  EXPECT_NE(decode_records(one(9, 1, "k"), 1, LocalKeys::kReject, out).message().find("unknown type 9"),
            std::string::npos);
  EXPECT_NE(decode_records(one(1, 0, "k"), 1, LocalKeys::kReject, out).message().find("clock 0"),
            std::string::npos);
  EXPECT_NE(decode_records(one(1, 1, "a b"), 1, LocalKeys::kReject, out).message().find("space"),
            std::string::npos);
  EXPECT_NE(decode_records(one(1, 1, ".k"), 1, LocalKeys::kReject, out).message().find("local key"),
            std::string::npos);
  EXPECT_TRUE(decode_records(one(1, 1, ".k"), 1, LocalKeys::kAccept, out).ok());
}

// Tests that a tombstone (type 6, issue 15 defect 13) is the fixed fields with no payload, 19 bytes with a
// 1-byte key, and decodes back to a Deleted record between other records.
TEST(Codec, TombstoneHasTypeSixAndNoPayload) {
  const Record tombstone{"k", Deleted{}, {3, 4}};
  EXPECT_EQ(encoded_size(tombstone), 19u);
  const std::vector<uint8_t> expected = {
      1, 'k', 6,                 // key length, key, type deleted
      3, 0,   0, 0, 0, 0, 0, 0,  // clock
      4, 0,   0, 0, 0, 0, 0, 0,  // writer
  };
  EXPECT_EQ(encode_records(std::vector<Record>{tombstone}), expected);
  std::vector<Record> records = sample_records();
  records.insert(records.begin() + 2, Record{"agent.boat1.mistyped", Deleted{}, {11, 12}});
  records.push_back(Record{"z", Deleted{}, {13, 14}});
  std::vector<Record> out;
  ASSERT_TRUE(
      decode_records(encode_records(records), static_cast<uint32_t>(records.size()), LocalKeys::kReject, out)
          .ok());
  EXPECT_EQ(out, records);
  EXPECT_TRUE(is_deleted(out[2].value));
}

// Tests that bad tombstone bytes get one error naming the record and field: a payload where none belongs
// (trailing bytes), a truncated header, clock 0, a local key from the wire, and type 7 (still unknown).
TEST(Codec, RejectsBadTombstoneBytes) {
  const std::vector<uint8_t> good = encode_records(std::vector<Record>{Record{"k", Deleted{}, {3, 4}}});
  std::vector<Record> out;
  auto error = [&](std::vector<uint8_t> bytes, uint32_t count = 1) {
    out.clear();
    Status s = decode_records(bytes, count, LocalKeys::kReject, out);
    if (s.ok()) return std::string("ok");
    EXPECT_TRUE(out.empty());
    return s.message();
  };
  std::vector<uint8_t> with_length = good;  // as if a tombstone carried a u32 length like a string
  with_length.insert(with_length.end(), 4, 0);
  EXPECT_EQ(error(with_length), "4 trailing bytes after 1 records");
  const std::vector<uint8_t> kk = encode_records(std::vector<Record>{Record{"kk", Deleted{}, {3, 4}}});
  EXPECT_EQ(error(std::vector<uint8_t>(kk.begin(), kk.end() - 1)), "record 0: key \"kk\": truncated header");
  std::vector<uint8_t> clock0 = good;
  clock0[3] = 0;
  EXPECT_EQ(error(clock0), "record 0: key \"k\": clock 0");
  std::vector<uint8_t> local = {2, '.', 'k'};
  local.insert(local.end(), good.begin() + 2, good.end());
  EXPECT_EQ(error(local), "record 0: local key \".k\" on the wire");
  std::vector<uint8_t> type7 = good;
  type7[2] = 7;
  EXPECT_EQ(error(type7), "record 0: key \"k\": unknown type 7");
  EXPECT_EQ(error(good), "ok");
  // The smallest record is now a tombstone: a count past what 19-byte records fill is refused up front.
  std::vector<uint8_t> two = good;
  two.insert(two.end(), good.begin(), good.end());
  EXPECT_EQ(error(two, 2), "ok");
  EXPECT_EQ(error(two, 3), "record count 3 exceeds what 38 bytes can hold");
}

// Tests that random garbage never crashes the decoder and usually fails cleanly.
TEST(Codec, SurvivesRandomGarbage) {
  std::mt19937_64 rng(1);
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    std::vector<uint8_t> junk(rng() % 200);
    for (auto& b : junk) b = static_cast<uint8_t>(rng());
    std::vector<Record> out;
    if (decode_records(junk, static_cast<uint32_t>(rng() % 4), LocalKeys::kReject, out).ok()) ++accepted;
  }
  EXPECT_LT(accepted, 2000);  // only the empty/zero-count cases and rare lucky strings decode
}

// Tests that flipping any single byte of a valid encoding never crashes and never yields wrong-length output.
TEST(Codec, SurvivesSingleByteCorruption) {
  auto records = sample_records();
  auto bytes = encode_records(records);
  for (size_t i = 0; i < bytes.size(); ++i) {
    auto bad = bytes;
    bad[i] ^= 0xff;
    std::vector<Record> out;
    Status s = decode_records(bad, static_cast<uint32_t>(records.size()), LocalKeys::kReject, out);
    if (s.ok()) {
      EXPECT_EQ(out.size(), records.size());
    } else {
      EXPECT_TRUE(out.empty());
    }
  }
}

}  // namespace
}  // namespace flotilla::kb
