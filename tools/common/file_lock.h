// FileLock: an advisory, exclusive lock (flock) that one process holds on a
// file for as long as the object lives, so that two lagr processes never write
// the same file at once. The lock is taken on a companion file `PATH.lock`,
// never on PATH itself: PATH is replaced by rename (atomic_file.h), which
// gives it a new inode, and a lock on the old inode would not exclude a
// process that opens the new one. The companion file is left in place (an
// empty file; removing it would race with a process about to lock it). The
// kernel releases the lock when the process dies, even by SIGKILL.
#pragma once

#include <optional>
#include <string>

namespace lagr {

class FileLock {
 public:
  // Locks PATH.lock without waiting. nullopt when another process holds it;
  // throws IoError naming the lock file when it cannot be created.
  static std::optional<FileLock> TryLock(const std::string& path);

  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&& other) noexcept;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  ~FileLock();  // unlocks

  const std::string& lock_path() const { return lock_path_; }

 private:
  FileLock(std::string lock_path, int fd) : lock_path_(std::move(lock_path)), fd_(fd) {}
  std::string lock_path_;
  int fd_ = -1;
};

}  // namespace lagr
