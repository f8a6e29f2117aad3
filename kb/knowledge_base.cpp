#include "kb/knowledge_base.h"

#include <sched.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace flotilla::kb {
namespace detail {

// Type byte 0 means "never set"; kDeleted marks a tombstone. Readers treat both as absent.
constexpr uint8_t kUnset = 0;
constexpr uint8_t kDeleted = static_cast<uint8_t>(ValueType::kDeleted);

inline bool holds_value(uint8_t type) {
  return type != kUnset && type != kDeleted;
}

inline bool is_scalar(uint8_t type) {
  return type == static_cast<uint8_t>(ValueType::kInt64) || type == static_cast<uint8_t>(ValueType::kDouble);
}

// One record. `seq` is both a sequence lock for lock-free scalar reads (odd while written) and the spin lock
// that serialises writers and readers of non-scalar values.
struct Slot {
  std::string key;
  uint32_t index = 0;
  bool global = false;

  std::atomic<uint32_t> seq{0};
  std::atomic<uint8_t> type{kUnset};
  std::atomic<uint64_t> scalar_bits{0};  // int64 or double bit pattern

  // Guarded by the lock (seq odd).
  Value heavy;  // strings and arrays only
  Version version;
  bool dirty = false;  // in KnowledgeBase::modified_ since the last collection
};

struct IndexTable {
  explicit IndexTable(size_t capacity)
      : mask(capacity - 1), entries(std::make_unique<std::atomic<uint64_t>[]>(capacity)) {}
  size_t mask;
  std::unique_ptr<std::atomic<uint64_t>[]> entries;  // 0 = empty, else (hash >> 32) << 32 | (index + 1)
  size_t used = 0;                                   // guarded by insert_mutex_
};

namespace {

inline void cpu_relax(int spins) {
  if (spins > 64) sched_yield();  // the holder was preempted: give it the core
}

// Takes the slot lock; returns the (odd) sequence to pass to unlock().
inline uint32_t lock(const Slot& s) {
  auto& seq = const_cast<std::atomic<uint32_t>&>(s.seq);
  for (int spins = 0;; ++spins) {
    uint32_t v = seq.load(std::memory_order_relaxed);
    if ((v & 1u) == 0 && seq.compare_exchange_weak(v, v + 1, std::memory_order_acquire)) return v + 1;
    cpu_relax(spins);
  }
}

inline void unlock(const Slot& s, uint32_t odd) {
  const_cast<std::atomic<uint32_t>&>(s.seq).store(odd + 1, std::memory_order_release);
}

struct ScalarRead {
  uint8_t type;
  uint64_t bits;
};

// Lock-free consistent read of (type, scalar bits).
inline ScalarRead read_scalar(const Slot& s) {
  for (int spins = 0;; ++spins) {
    uint32_t before = s.seq.load(std::memory_order_acquire);
    if (before & 1u) {
      cpu_relax(spins);
      continue;
    }
    // Acquire loads keep the re-check of seq after the data loads (free on x86; no fence, so TSan follows
    // it).
    ScalarRead r{s.type.load(std::memory_order_acquire), s.scalar_bits.load(std::memory_order_acquire)};
    if (s.seq.load(std::memory_order_relaxed) == before) return r;
  }
}

inline uint64_t hash_key(std::string_view key) {
  return std::hash<std::string_view>{}(key);
}

inline uint64_t double_bits(double d) {
  return std::bit_cast<uint64_t>(d);
}
inline double bits_double(uint64_t b) {
  return std::bit_cast<double>(b);
}

Value scalar_value(uint8_t type, uint64_t bits) {
  if (type == static_cast<uint8_t>(ValueType::kInt64)) return static_cast<int64_t>(bits);
  return bits_double(bits);
}

// Reads the full value; call with the lock held or with a consistent scalar snapshot.
Value value_locked(const Slot& s) {
  uint8_t t = s.type.load(std::memory_order_relaxed);
  if (is_scalar(t)) return scalar_value(t, s.scalar_bits.load(std::memory_order_relaxed));
  return s.heavy;
}

// Stores `value` into a locked slot. Release stores: a reader that sees the new data also sees seq odd (or
// later) on its re-check, so it retries instead of pairing new data with an old sequence.
void store_locked(Slot& s, Value&& value) {
  uint8_t t = static_cast<uint8_t>(type_of(value));
  if (auto* i = std::get_if<int64_t>(&value)) {
    s.scalar_bits.store(static_cast<uint64_t>(*i), std::memory_order_release);
  } else if (auto* d = std::get_if<double>(&value)) {
    s.scalar_bits.store(double_bits(*d), std::memory_order_release);
  } else {
    s.heavy = std::move(value);
  }
  s.type.store(t, std::memory_order_release);
}

}  // namespace
}  // namespace detail

using detail::Slot;

const std::string& KnowledgeBase::Handle::key() const {
  return slot_->key;
}

KnowledgeBase::KnowledgeBase(WriterId self) : self_(self) {
  tables_.push_back(std::make_unique<detail::IndexTable>(1024));
  table_.store(tables_.back().get(), std::memory_order_release);
}

KnowledgeBase::~KnowledgeBase() = default;

Slot* KnowledgeBase::slot_at(uint32_t index) const {
  Slot* chunk = chunks_[index >> kChunkBits].load(std::memory_order_acquire);
  return &chunk[index & (kChunkSize - 1)];
}

Slot* KnowledgeBase::find(std::string_view key) const {
  const uint64_t h = detail::hash_key(key);
  const uint64_t tag = h >> 32;
  const detail::IndexTable* t = table_.load(std::memory_order_acquire);
  for (size_t i = h & t->mask;; i = (i + 1) & t->mask) {
    uint64_t e = t->entries[i].load(std::memory_order_acquire);
    if (e == 0) return nullptr;
    if ((e >> 32) == tag) {
      Slot* s = slot_at(static_cast<uint32_t>(e & 0xffffffffu) - 1);
      if (s->key == key) return s;
    }
  }
}

Slot* KnowledgeBase::find_or_insert(std::string_view key) {
  if (Slot* s = find(key)) return s;
  std::lock_guard<std::mutex> guard(insert_mutex_);
  if (Slot* s = find(key)) return s;  // inserted while we waited

  const uint32_t index = size_.load(std::memory_order_relaxed);
  if ((index >> kChunkBits) >= kMaxChunks) {
    std::fprintf(stderr, "flotilla kb: more than %u keys\n", kMaxChunks * kChunkSize);
    std::abort();
  }
  if ((index & (kChunkSize - 1)) == 0) {
    chunk_owners_.push_back(std::make_unique<Slot[]>(kChunkSize));
    chunks_[index >> kChunkBits].store(chunk_owners_.back().get(), std::memory_order_release);
  }
  Slot* s = slot_at(index);
  s->key.assign(key);
  s->index = index;
  s->global = !is_local_key(key);

  // Grow at half load so probes stay short; readers keep using the old table until the new one is published.
  detail::IndexTable* t = table_.load(std::memory_order_relaxed);
  if ((t->used + 1) * 2 > t->mask + 1) {
    auto bigger = std::make_unique<detail::IndexTable>((t->mask + 1) * 2);
    for (size_t i = 0; i <= t->mask; ++i) {
      uint64_t e = t->entries[i].load(std::memory_order_relaxed);
      if (e == 0) continue;
      const Slot* old = slot_at(static_cast<uint32_t>(e & 0xffffffffu) - 1);
      size_t j = detail::hash_key(old->key) & bigger->mask;
      while (bigger->entries[j].load(std::memory_order_relaxed) != 0) j = (j + 1) & bigger->mask;
      bigger->entries[j].store(e, std::memory_order_relaxed);
    }
    bigger->used = t->used;
    t = bigger.get();
    tables_.push_back(std::move(bigger));
    table_.store(t, std::memory_order_release);
  }
  const uint64_t h = detail::hash_key(key);
  size_t j = h & t->mask;
  while (t->entries[j].load(std::memory_order_relaxed) != 0) j = (j + 1) & t->mask;
  t->entries[j].store(((h >> 32) << 32) | (uint64_t{index} + 1), std::memory_order_release);
  ++t->used;
  size_.store(index + 1, std::memory_order_release);
  return s;
}

KnowledgeBase::Handle KnowledgeBase::handle(std::string_view key) {
  if (std::string_view why = key_error(key); !why.empty()) {
    std::fprintf(stderr, "flotilla kb: handle(\"%.*s\"): %.*s\n", static_cast<int>(key.size()), key.data(),
                 static_cast<int>(why.size()), why.data());
    std::abort();
  }
  return Handle(find_or_insert(key));
}

void KnowledgeBase::mark_modified(Slot& s) {
  // Called with the slot locked. The first change since a collection queues the key, once.
  if (!s.global || s.dirty) return;
  s.dirty = true;
  std::lock_guard<std::mutex> guard(modified_mutex_);
  modified_.push_back(s.index);
}

void KnowledgeBase::write_local(Slot& s, Value&& value) {
  const uint32_t odd = detail::lock(s);
  detail::store_locked(s, std::move(value));
  // Holding the slot lock, s.version.clock <= clock_ (merges advance clock_ first), so this is past both.
  s.version = Version{next_clock(), self_};
  mark_modified(s);
  detail::unlock(s, odd);
}

void KnowledgeBase::write_local_scalar(Slot& s, uint8_t type, uint64_t bits) {
  const uint32_t odd = detail::lock(s);
  s.scalar_bits.store(bits, std::memory_order_release);
  s.type.store(type, std::memory_order_release);
  s.version = Version{next_clock(), self_};
  mark_modified(s);
  detail::unlock(s, odd);
}

Status KnowledgeBase::erase(std::string_view key) {
  return set(key, Deleted{});
}

void KnowledgeBase::erase(Handle h) {
  write_local(*h.slot_, Deleted{});
}

Status KnowledgeBase::set(std::string_view key, Value value) {
  if (std::string_view why = key_error(key); !why.empty()) {
    return Status::error("key \"" + std::string(key.substr(0, 64)) + "\": " + std::string(why));
  }
  write_local(*find_or_insert(key), std::move(value));
  return Status();
}

void KnowledgeBase::set(Handle h, int64_t value) {
  write_local_scalar(*h.slot_, static_cast<uint8_t>(ValueType::kInt64), static_cast<uint64_t>(value));
}

void KnowledgeBase::set(Handle h, double value) {
  write_local_scalar(*h.slot_, static_cast<uint8_t>(ValueType::kDouble), detail::double_bits(value));
}

void KnowledgeBase::set(Handle h, Value value) {
  write_local(*h.slot_, std::move(value));
}

std::optional<Value> KnowledgeBase::get(Handle h) const {
  const Slot& s = *h.slot_;
  detail::ScalarRead r = detail::read_scalar(s);
  if (r.type == detail::kUnset) return std::nullopt;
  if (detail::is_scalar(r.type)) return detail::scalar_value(r.type, r.bits);
  const uint32_t odd = detail::lock(s);
  std::optional<Value> v;
  if (detail::holds_value(s.type.load(std::memory_order_relaxed))) v = detail::value_locked(s);
  detail::unlock(s, odd);
  return v;
}

std::optional<Value> KnowledgeBase::get(std::string_view key) const {
  const Slot* s = find(key);
  if (s == nullptr) return std::nullopt;
  return get(Handle(const_cast<Slot*>(s)));
}

std::optional<double> KnowledgeBase::get_double(Handle h) const {
  detail::ScalarRead r = detail::read_scalar(*h.slot_);
  if (r.type == static_cast<uint8_t>(ValueType::kDouble)) return detail::bits_double(r.bits);
  if (r.type == static_cast<uint8_t>(ValueType::kInt64))
    return static_cast<double>(static_cast<int64_t>(r.bits));
  return std::nullopt;
}

std::optional<double> KnowledgeBase::get_double(std::string_view key) const {
  const Slot* s = find(key);
  if (s == nullptr) return std::nullopt;
  return get_double(Handle(const_cast<Slot*>(s)));
}

std::optional<int64_t> KnowledgeBase::get_int(Handle h) const {
  detail::ScalarRead r = detail::read_scalar(*h.slot_);
  if (r.type == static_cast<uint8_t>(ValueType::kInt64)) return static_cast<int64_t>(r.bits);
  return std::nullopt;
}

std::optional<int64_t> KnowledgeBase::get_int(std::string_view key) const {
  const Slot* s = find(key);
  if (s == nullptr) return std::nullopt;
  return get_int(Handle(const_cast<Slot*>(s)));
}

std::optional<Record> KnowledgeBase::get_record(std::string_view key) const {
  const Slot* s = find(key);
  if (s == nullptr) return std::nullopt;
  const uint32_t odd = detail::lock(*s);
  std::optional<Record> r;
  if (detail::holds_value(s->type.load(std::memory_order_relaxed)))
    r = Record{s->key, detail::value_locked(*s), s->version};
  detail::unlock(*s, odd);
  return r;
}

uint64_t KnowledgeBase::next_clock() {
  // Saturates at 2^64 - 1 instead of wrapping to 0 (a clock-0 record is malformed on the wire, and every
  // write after a wrap would lose to what the fleet holds). The receiver bounds how far a peer can push us.
  uint64_t current = clock_.load(std::memory_order_relaxed);
  uint64_t next = 0;
  do {
    next = current == UINT64_MAX ? current : current + 1;
  } while (
      !clock_.compare_exchange_weak(current, next, std::memory_order_acq_rel, std::memory_order_relaxed));
  return next;
}

void KnowledgeBase::advance_clock(uint64_t seen) {
  uint64_t current = clock_.load(std::memory_order_relaxed);
  while (current < seen && !clock_.compare_exchange_weak(current, seen, std::memory_order_acq_rel)) {
  }
}

ApplyResult KnowledgeBase::merge(const Record& record, bool allow_local) {
  if (!key_error(record.key).empty()) return ApplyResult::kRejected;
  if (!allow_local && is_local_key(record.key)) return ApplyResult::kRejected;
  Slot& s = *find_or_insert(record.key);
  advance_clock(record.version.clock);
  const uint32_t odd = detail::lock(s);
  ApplyResult result = ApplyResult::kStale;
  if (record.version > s.version) {
    Value copy = record.value;
    detail::store_locked(s, std::move(copy));
    s.version = record.version;
    result = ApplyResult::kApplied;
  }
  detail::unlock(s, odd);
  return result;
}

ApplyResult KnowledgeBase::apply_remote(const Record& record) {
  return merge(record, /*allow_local=*/false);
}

ApplyResult KnowledgeBase::restore(const Record& record) {
  return merge(record, /*allow_local=*/true);
}

std::vector<Record> KnowledgeBase::collect_deltas() {
  std::vector<uint32_t> changed;
  {
    std::lock_guard<std::mutex> guard(modified_mutex_);
    changed.swap(modified_);
  }
  std::vector<Record> out;
  out.reserve(changed.size());
  for (uint32_t index : changed) {
    Slot& s = *slot_at(index);
    const uint32_t odd = detail::lock(s);
    out.push_back(Record{s.key, detail::value_locked(s), s.version});
    s.dirty = false;
    detail::unlock(s, odd);
  }
  return out;
}

std::vector<Record> KnowledgeBase::scan(bool tombstones, const std::function<bool(const Slot&)>& keep) const {
  std::vector<Record> out;
  const uint32_t count = static_cast<uint32_t>(size());
  for (uint32_t i = 0; i < count; ++i) {
    const Slot& s = *slot_at(i);
    const uint32_t odd = detail::lock(s);
    const uint8_t type = s.type.load(std::memory_order_relaxed);
    if (type != detail::kUnset && (tombstones || type != detail::kDeleted) && keep(s)) {
      out.push_back(Record{s.key, detail::value_locked(s), s.version});
    }
    detail::unlock(s, odd);
  }
  std::sort(out.begin(), out.end(), [](const Record& a, const Record& b) { return a.key < b.key; });
  return out;
}

std::vector<Record> KnowledgeBase::records(std::string_view prefix) const {
  return scan(/*tombstones=*/false,
              [&](const Slot& s) { return std::string_view(s.key).starts_with(prefix); });
}

std::vector<Record> KnowledgeBase::all_records() const {
  return scan(/*tombstones=*/true, [](const Slot&) { return true; });
}

std::vector<Record> KnowledgeBase::records_written_by(WriterId writer) const {
  // Tombstones included: a deletion is re-sent like the writer's other writes, so a peer that missed it
  // (offline, or a lost datagram) still learns it.
  return scan(/*tombstones=*/true, [&](const Slot& s) { return s.global && s.version.writer == writer; });
}

}  // namespace flotilla::kb
