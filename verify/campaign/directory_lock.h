// One campaign per output folder: an exclusive lock on DIR/.lock, held while `flotilla verify` writes DIR.
// Two campaigns started on the same folder would both append to trials.csv and remove each other's trial
// folders (a trial then fails with "vehicle p4 exited with code 2"); the second one stops at once instead,
// naming the process that holds the folder. flock(2): the kernel drops the lock when the holder exits, so a
// crashed or killed campaign leaves nothing to clean up and can be resumed at once.
#pragma once

#include <string>

#include "kb/status.h"

namespace flotilla::verify {

class DirectoryLock {
 public:
  DirectoryLock() = default;
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;
  DirectoryLock(DirectoryLock&& other) noexcept;
  DirectoryLock& operator=(DirectoryLock&& other) noexcept;
  ~DirectoryLock();

  /// Locks the existing folder @p dir for this process into @p out. Fails with "DIR is in use by another
  /// campaign (pid N)" if another lock holds it, or naming DIR/.lock and the OS reason.
  [[nodiscard]] static Status acquire(const std::string& dir, DirectoryLock& out);

  /// True while this object holds a lock.
  bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

}  // namespace flotilla::verify
