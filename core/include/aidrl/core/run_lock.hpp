/// @file run_lock.hpp
/// One writer per folder. A process that writes a run folder (`aidrl train`,
/// each unit of `aidrl experiment`) or an experiment's output folder holds an
/// exclusive flock() on a lock file in it, so a second process fails at once
/// instead of interleaving its files with the first one's (two experiments
/// into one --out used to lose evaluations for good). The kernel drops the
/// lock when the holder's process ends, however it ends (kill -9 included),
/// so a lock file left behind never blocks anyone: only a live holder does.
#pragma once

#include <aidrl/core/errors.hpp>

#include <string>
#include <vector>

namespace aidrl {

/// The folder is being written by another process, or by another thread of
/// this one. The message names the holder (pid, host, command) and says how
/// to proceed.
class RunLockedError : public IoError {
 public:
  using IoError::IoError;
};

/// The lock file of a run folder and of an unsharded experiment's folder.
inline const char *const kRunLockFile = ".aidrl.lock";

/// An exclusive lock on a folder, held from construction to destruction.
///
/// Taking it creates the folder if needed, writes the holder's pid, host and
/// command line into the lock file (for the message another process gets),
/// and then removes what interrupted atomic writes left in the folder and in
/// the subfolders it covers (a run folder's checkpoints/): no one else
/// writes there while the lock is held. Other subfolders are left alone.
///
/// Locks nest on one thread: a second RunLock on the same folder and lock
/// file from the thread that holds it shares the held lock (an experiment
/// locks a unit's folder, then the unit's Trainer locks it again). From any
/// other thread it fails like one from another process.
///
/// flock() locks work across the hosts of NFS (Linux 2.6.12 and later) and
/// of Lustre or BeeGFS mounted with flock support; a file system without
/// lock support is an IoError, not a silent pass.
class RunLock {
 public:
  /// Locks folder through folder/lock_file; covered: its subfolders that
  /// the lock also cleans (default: a run folder's). Throws RunLockedError
  /// if another holds it, IoError if the folder or the lock file cannot be made.
  explicit RunLock(const std::string &folder, const std::string &lock_file = kRunLockFile,
                   const std::vector<std::string> &covered = {"checkpoints"});
  ~RunLock();
  RunLock(const RunLock &) = delete;
  RunLock &operator=(const RunLock &) = delete;

  /// The folder, as given.
  const std::string &folder() const { return folder_; }

 private:
  std::string folder_;
  std::string key_;  // canonical path of the lock file: this process's registry key
};

}  // namespace aidrl
