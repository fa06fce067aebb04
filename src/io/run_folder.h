#pragma once
/// The folder of one run (`uavsim run --out DIR`): which of its files uavsim writes, and the
/// lock that keeps a second process out of it while a run writes there (docs/run-output.md).
#include <string>
#include <vector>

namespace uav::io {

/// The lock file's name inside a run folder.
inline constexpr const char* kRunLockName = ".uavsim.lock";

/// Whether `relative` (a path inside a run folder, relative to it) names a file `uavsim run`
/// writes: summary.json, track.csv, plans.json, scenario.json, figure.png, leg-N.png,
/// frames/frame-N.png, a team's allocations.json, track-ID.csv and plans-ID.json, or the hidden
/// temporary `.NAME.uavsim-PID.tmp` of one of those that a killed process can leave. The lock file
/// is not one of them.
bool isRunOutputName(const std::string& relative);

/// The files of `dir` that `uavsim run` writes (relative paths, sorted): when there are any, the
/// folder holds another run's files. Nothing when `dir` does not exist.
std::vector<std::string> runOutputsIn(const std::string& dir);

/// Removes the files runOutputsIn lists, summary.json first (so that a process killed halfway
/// leaves no record beside a part of the figures), then frames/ when that leaves it empty. A
/// user's other files stay. Throws OutputError naming a file that cannot be removed.
void removeRunOutputs(const std::string& dir);

/// An advisory lock (flock) on DIR/.uavsim.lock, held for as long as the object lives, so that
/// two processes never write into one run folder. The lock file holds the owner's process id;
/// it is removed when the lock is let go (after a SIGKILL it stays, unlocked, and the next run
/// takes it over). Not copyable.
class RunFolderLock {
 public:
  /// Takes the lock at once or throws OutputError "another uavsim is writing into DIR (pid N)
  /// ...". `dir` must exist.
  explicit RunFolderLock(const std::string& dir);
  ~RunFolderLock();
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace uav::io
