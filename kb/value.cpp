#include "kb/value.h"

#include "kb/record.h"

namespace flotilla::kb {

std::string_view type_name(ValueType t) {
  switch (t) {
    case ValueType::kInt64:
      return "int64";
    case ValueType::kDouble:
      return "double";
    case ValueType::kString:
      return "string";
    case ValueType::kInt64Array:
      return "int64[]";
    case ValueType::kDoubleArray:
      return "double[]";
    case ValueType::kDeleted:
      return "deleted";
  }
  return "unknown";
}

std::string_view key_error(std::string_view key) {
  if (key.empty()) return "empty key";
  if (key.size() > kMaxKeyBytes) return "key longer than 255 bytes";
  for (char c : key) {
    if (c <= ' ' || c > '~') return "key has a space, control or non-ASCII byte";
  }
  return {};
}

std::string_view agent_id_error(std::string_view id) {
  static_assert(sizeof("agent.") - 1 + kMaxAgentIdBytes + sizeof(".algorithm.active") - 1 <= kMaxKeyBytes);
  if (id.empty()) return "must not be empty";
  if (id.size() > kMaxAgentIdBytes) return "longer than 64 bytes (every agent.{id}.* key must fit 255 bytes)";
  for (char c : id) {
    const bool alnum = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
    if (!alnum && c != '_' && c != '-') return "may hold only letters, digits, '_' and '-'";
  }
  return {};
}

WriterId writer_id_for(std::string_view agent_id) {
  uint64_t h = 14695981039346656037ull;
  for (char c : agent_id) {
    h ^= static_cast<uint8_t>(c);
    h *= 1099511628211ull;
  }
  return h == 0 ? 1 : h;
}

}  // namespace flotilla::kb
