// The fleet-wide lockstep clock for SIL (loop.lockstep_fd): a tick gate in shared memory that the SIL
// launcher creates and every daemon of one mission maps. Tick N+1 starts only when every daemon has finished
// tick N, so the fleet keeps one virtual clock however loaded the machine is (no tick is ever late or
// skipped) and runs as fast as its slowest member. Real vehicles never use it: their clock is the world's.
#pragma once

#include <cstdint>

#include "kb/status.h"
#include "kb/unique_fd.h"

namespace flotilla::daemon {

class LockstepGate {
 public:
  /// Creates a gate for `parties` daemons that opens `tick_limit` times at most (0 = no limit: the fleet
  /// then waits there until stopped). `fd` receives a memfd (close-on-exec) to hand to the daemons.
  static Status create(uint32_t parties, uint64_t tick_limit, UniqueFd& fd);

  /// Maps the gate behind an fd from create(); fails on anything else.
  static Status attach(int fd, LockstepGate& out);

  LockstepGate() = default;
  LockstepGate(LockstepGate&& other) noexcept;
  LockstepGate& operator=(LockstepGate&& other) noexcept;
  LockstepGate(const LockstepGate&) = delete;
  LockstepGate& operator=(const LockstepGate&) = delete;
  ~LockstepGate();

  /// This daemon is ready for its next tick. Call once per tick, then wait() until it returns true.
  void arrive();

  /// Blocks until every party has arrived since this party's last arrive(), or `timeout_ms` passed (false,
  /// so the caller can look at its signal flags and wait again).
  bool wait(int timeout_ms);

  /// Openings so far (= ticks the fleet has started).
  uint64_t openings() const;

  /// Moves the limit on openings (0 = none), e.g. so that the fleet never runs far ahead of an observer who
  /// reads what it sends. Raising it lets a fleet waiting at the old limit go on.
  void set_tick_limit(uint64_t tick_limit);

  struct Shared;

 private:
  void try_open();

  Shared* shared_ = nullptr;
  uint32_t ticket_ = 0;  // the opening count seen at arrive(): open once it moves on
};

}  // namespace flotilla::daemon
