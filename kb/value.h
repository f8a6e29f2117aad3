// The typed values a knowledge record holds.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace flotilla::kb {

/// Record types. The numbers are wire ids (docs/PROTOCOL.md): never renumber, never reuse.
enum class ValueType : uint8_t {
  kInt64 = 1,
  kDouble = 2,
  kString = 3,
  kInt64Array = 4,
  kDoubleArray = 5,
  kDeleted = 6,  ///< a tombstone: the key was deleted (no payload)
};

/// The value of a deleted key (a tombstone). It is written, versioned and merged like any other value, so
/// a deletion reaches every replica; readers see the key as absent (docs/KB.md, "Deletion").
struct Deleted {
  friend bool operator==(const Deleted&, const Deleted&) = default;
};

/// One value; the variant index + 1 is its ValueType.
using Value = std::variant<int64_t, double, std::string, std::vector<int64_t>, std::vector<double>, Deleted>;

/// The wire type of `v`.
inline ValueType type_of(const Value& v) {
  return static_cast<ValueType>(v.index() + 1);
}

/// True if `t` is one of the ValueType enumerators.
inline bool is_valid_type(uint8_t t) {
  return t >= 1 && t <= 6;
}

/// True if `v` is a tombstone (the key was deleted).
inline bool is_deleted(const Value& v) {
  return std::holds_alternative<Deleted>(v);
}

/// "int64", "double", "string", "int64[]", "double[]", "deleted".
std::string_view type_name(ValueType t);

}  // namespace flotilla::kb
