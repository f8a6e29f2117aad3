#include "kb/codec.h"

#include <string>

namespace flotilla::kb {
namespace {

struct PayloadSize {
  size_t operator()(int64_t) const { return 8; }
  size_t operator()(double) const { return 8; }
  size_t operator()(const std::string& s) const { return 4 + s.size(); }
  size_t operator()(const std::vector<int64_t>& v) const { return 4 + 8 * v.size(); }
  size_t operator()(const std::vector<double>& v) const { return 4 + 8 * v.size(); }
  size_t operator()(Deleted) const { return 0; }
};

// key_len(1) key type(1) clock(8) writer(8)
constexpr size_t kFixedBytes = 1 + 1 + 8 + 8;

Status fail(std::string why) {
  return Status::error(std::move(why));
}

}  // namespace

size_t encoded_size(const Record& record) {
  return kFixedBytes + record.key.size() + std::visit(PayloadSize{}, record.value);
}

void encode_record(const Record& record, ByteWriter& out) {
  out.u8(static_cast<uint8_t>(record.key.size()));
  out.bytes(record.key);
  out.u8(static_cast<uint8_t>(type_of(record.value)));
  out.u64(record.version.clock);
  out.u64(record.version.writer);
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, int64_t>) {
          out.u64(static_cast<uint64_t>(v));
        } else if constexpr (std::is_same_v<T, double>) {
          out.f64(v);
        } else if constexpr (std::is_same_v<T, std::string>) {
          out.u32(static_cast<uint32_t>(v.size()));
          out.bytes(v);
        } else if constexpr (std::is_same_v<T, Deleted>) {
          // A tombstone has no payload.
        } else {
          out.u32(static_cast<uint32_t>(v.size()));
          for (auto x : v) {
            if constexpr (std::is_same_v<T, std::vector<double>>) {
              out.f64(x);
            } else {
              out.u64(static_cast<uint64_t>(x));
            }
          }
        }
      },
      record.value);
}

std::vector<uint8_t> encode_records(std::span<const Record> records) {
  std::vector<uint8_t> out;
  size_t total = 0;
  for (const Record& r : records) total += encoded_size(r);
  out.reserve(total);
  ByteWriter w(out);
  for (const Record& r : records) encode_record(r, w);
  return out;
}

Status decode_record(ByteReader& in, LocalKeys local, Record& out) {
  uint8_t key_len = 0;
  if (!in.u8(key_len)) return fail("truncated before key length");
  if (key_len == 0) return fail("key length 0");
  std::span<const uint8_t> key_bytes;
  if (!in.bytes(key_len, key_bytes))
    return fail("key length " + std::to_string(key_len) + " exceeds the input");
  std::string key(key_bytes.begin(), key_bytes.end());
  if (std::string_view why = key_error(key); !why.empty()) return fail(std::string(why));
  if (local == LocalKeys::kReject && is_local_key(key)) return fail("local key \"" + key + "\" on the wire");

  uint8_t type = 0;
  Version version;
  if (!in.u8(type) || !in.u64(version.clock) || !in.u64(version.writer)) {
    return fail("key \"" + key + "\": truncated header");
  }
  if (!is_valid_type(type)) return fail("key \"" + key + "\": unknown type " + std::to_string(type));
  if (version.clock == 0) return fail("key \"" + key + "\": clock 0");

  Value value;
  switch (static_cast<ValueType>(type)) {
    case ValueType::kInt64: {
      uint64_t v = 0;
      if (!in.u64(v)) return fail("key \"" + key + "\": truncated int64");
      value = static_cast<int64_t>(v);
      break;
    }
    case ValueType::kDouble: {
      double v = 0;
      if (!in.f64(v)) return fail("key \"" + key + "\": truncated double");
      value = v;
      break;
    }
    case ValueType::kString: {
      uint32_t n = 0;
      std::span<const uint8_t> b;
      if (!in.u32(n)) return fail("key \"" + key + "\": truncated string length");
      if (n > kMaxValueBytes)
        return fail("key \"" + key + "\": string length " + std::to_string(n) + " over limit");
      if (!in.bytes(n, b))
        return fail("key \"" + key + "\": string length " + std::to_string(n) + " exceeds the input");
      value = std::string(b.begin(), b.end());
      break;
    }
    case ValueType::kInt64Array:
    case ValueType::kDoubleArray: {
      uint32_t n = 0;
      if (!in.u32(n)) return fail("key \"" + key + "\": truncated array length");
      // Check against the input before allocating: a hostile count cannot make us allocate.
      if (n > kMaxValueBytes / 8 || size_t{n} * 8 > in.remaining()) {
        return fail("key \"" + key + "\": array count " + std::to_string(n) + " exceeds the input");
      }
      if (type == static_cast<uint8_t>(ValueType::kInt64Array)) {
        std::vector<int64_t> v(n);
        for (auto& x : v) {
          uint64_t bits = 0;
          (void)in.u64(bits);
          x = static_cast<int64_t>(bits);
        }
        value = std::move(v);
      } else {
        std::vector<double> v(n);
        for (auto& x : v) (void)in.f64(x);
        value = std::move(v);
      }
      break;
    }
    case ValueType::kDeleted:
      value = Deleted{};  // no payload: the next record (or the end) follows the writer field
      break;
  }
  out = Record{std::move(key), std::move(value), version};
  return Status();
}

Status decode_records(std::span<const uint8_t> bytes, uint32_t count, LocalKeys local,
                      std::vector<Record>& out) {
  // The smallest record is kFixedBytes + 1 key byte (a tombstone): a count beyond that is a lie, reject
  // before reserving.
  if (size_t{count} * (kFixedBytes + 1) > bytes.size()) {
    return fail("record count " + std::to_string(count) + " exceeds what " + std::to_string(bytes.size()) +
                " bytes can hold");
  }
  ByteReader in(bytes);
  const size_t before = out.size();
  out.reserve(before + count);
  for (uint32_t i = 0; i < count; ++i) {
    Record r;
    if (Status s = decode_record(in, local, r); !s.ok()) {
      out.resize(before);
      return fail("record " + std::to_string(i) + ": " + s.message());
    }
    out.push_back(std::move(r));
  }
  if (in.remaining() != 0) {
    out.resize(before);
    return fail(std::to_string(in.remaining()) + " trailing bytes after " + std::to_string(count) +
                " records");
  }
  return Status();
}

}  // namespace flotilla::kb
