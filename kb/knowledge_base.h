// The knowledge base: a thread-safe, typed key-value store, the only state algorithms see.
//
// Keys are never removed once created, so record slots never move: a Handle stays valid for the life of the
// KnowledgeBase and reads through it need no lookup. A deletion is a write of a tombstone (kb::Deleted): the
// slot stays, readers see the key as absent. Scalar reads (int64, double) are lock-free (a per-record
// sequence lock); writes and reads of strings/arrays take a per-record spin lock. Merge rule and layout:
// docs/KB.md.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kb/record.h"
#include "kb/status.h"
#include "kb/value.h"

namespace flotilla::kb {

namespace detail {
struct Slot;
struct IndexTable;
}  // namespace detail

/// What happened to a record offered by apply_remote().
enum class ApplyResult : uint8_t {
  kApplied,   ///< its version was newer: the KB now holds it
  kStale,     ///< the KB already holds this version or a newer one
  kRejected,  ///< a local ('.') key or an invalid key: remote records may not touch them
};

class KnowledgeBase {
 public:
  /// A cheap reference to one record, for hot paths without string lookups. Valid while the KB lives.
  class Handle {
   public:
    Handle() = default;
    bool valid() const { return slot_ != nullptr; }
    /// The record's key.
    const std::string& key() const;

   private:
    friend class KnowledgeBase;
    explicit Handle(detail::Slot* slot) : slot_(slot) {}
    detail::Slot* slot_ = nullptr;
  };

  /// A KB whose local writes are stamped with writer id `self`.
  explicit KnowledgeBase(WriterId self);
  ~KnowledgeBase();
  KnowledgeBase(const KnowledgeBase&) = delete;
  KnowledgeBase& operator=(const KnowledgeBase&) = delete;

  /// The writer id stamped on local writes.
  WriterId self() const { return self_; }

  /// The handle of `key`, creating an unset record if needed.
  /// @pre key_error(key) is empty (keys built by code; user keys go through set()/check first). Aborts
  /// otherwise.
  Handle handle(std::string_view key);

  /// Writes `value` locally: a new version with a clock past anything seen. Fails if the key is invalid.
  Status set(std::string_view key, Value value);
  void set(Handle h, int64_t value);
  void set(Handle h, double value);
  void set(Handle h, Value value);

  /// Deletes `key` locally: writes a tombstone (kb::Deleted) with a new version, which travels and merges
  /// like any write; a later write of any type revives the key. Fails if the key is invalid.
  /// @see set
  Status erase(std::string_view key);
  void erase(Handle h);

  /// The value of `key`, or nullopt if it was never set or is deleted.
  std::optional<Value> get(std::string_view key) const;
  std::optional<Value> get(Handle h) const;
  /// A double (int64 values convert), or nullopt if unset, deleted or of another type. Lock-free.
  std::optional<double> get_double(std::string_view key) const;
  std::optional<double> get_double(Handle h) const;
  /// An int64, or nullopt if unset, deleted or of another type. Lock-free.
  std::optional<int64_t> get_int(std::string_view key) const;
  std::optional<int64_t> get_int(Handle h) const;
  /// The whole record (value and version), or nullopt if unset or deleted.
  std::optional<Record> get_record(std::string_view key) const;

  /// Merges a record from another replica: it wins iff its version is greater than the one held.
  /// Advances the Lamport clock past its clock either way. Remote records are not marked for sending.
  ApplyResult apply_remote(const Record& record);

  /// Puts back a record exactly as saved (snapshot load): like apply_remote() but local keys are allowed.
  ApplyResult restore(const Record& record);

  /// Every global record changed by a local write since the last call, once each with its latest value
  /// (tombstones included). Resets the changed set. No old values are queued.
  std::vector<Record> collect_deltas();

  /// All set records whose key starts with `prefix`, sorted by key. Deleted keys are left out.
  std::vector<Record> records(std::string_view prefix = {}) const;

  /// Every set record, tombstones included, sorted by key (snapshots: a deletion must survive a restart).
  std::vector<Record> all_records() const;

  /// All set global records last written by `writer`, tombstones included (for anti-entropy resync), sorted
  /// by key.
  std::vector<Record> records_written_by(WriterId writer) const;

  /// Number of keys (including unset ones created by handle() and deleted ones).
  size_t size() const { return size_.load(std::memory_order_acquire); }

  /// The Lamport clock: greater than or equal to every version clock held. It never wraps: at 2^64 - 1 local
  /// writes keep that clock (and lose ties to greater writer ids).
  uint64_t clock() const { return clock_.load(std::memory_order_acquire); }

 private:
  static constexpr uint32_t kChunkBits = 10;
  static constexpr uint32_t kChunkSize = 1u << kChunkBits;
  static constexpr uint32_t kMaxChunks = 4096;  // 4M keys

  detail::Slot* find(std::string_view key) const;
  detail::Slot* find_or_insert(std::string_view key);
  detail::Slot* slot_at(uint32_t index) const;
  void write_local(detail::Slot& slot, Value&& value);
  void write_local_scalar(detail::Slot& slot, uint8_t type, uint64_t bits);
  void mark_modified(detail::Slot& slot);
  ApplyResult merge(const Record& record, bool allow_local);
  void advance_clock(uint64_t seen);
  uint64_t next_clock();  // clock_ + 1, saturating at UINT64_MAX (never wraps)
  std::vector<Record> scan(bool tombstones, const std::function<bool(const detail::Slot&)>& keep) const;

  const WriterId self_;
  std::atomic<uint64_t> clock_{0};
  std::atomic<uint32_t> size_{0};

  // Slots live in fixed-size chunks that never move; readers index chunks_ without locks.
  std::array<std::atomic<detail::Slot*>, kMaxChunks> chunks_{};
  std::vector<std::unique_ptr<detail::Slot[]>> chunk_owners_;  // guarded by insert_mutex_

  // Open-addressing index key -> slot, grown by copy and republished; old tables are kept (readers may hold
  // them) and freed with the KB, which bounds them to less than the live table's size.
  std::atomic<detail::IndexTable*> table_{nullptr};
  std::vector<std::unique_ptr<detail::IndexTable>> tables_;  // guarded by insert_mutex_
  std::mutex insert_mutex_;

  std::mutex modified_mutex_;
  std::vector<uint32_t> modified_;  // guarded by modified_mutex_
};

}  // namespace flotilla::kb
