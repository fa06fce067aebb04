#include "io/run_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string_view>
#include <system_error>

#include "io/atomic_file.h"

namespace uav::io {
namespace {

namespace fs = std::filesystem;

constexpr std::array<std::string_view, 6> kRecordNames{
    "summary.json", "track.csv", "plans.json", "scenario.json", "figure.png", "allocations.json"};

// PREFIX ID SUFFIX with ID a team's UAV id (letters, digits, - and _), as track-UAV-2.csv.
bool isUavFile(std::string_view name, std::string_view prefix, std::string_view suffix) {
  if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) ||
      !name.ends_with(suffix))
    return false;
  const std::string_view id =
      name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  return std::all_of(id.begin(), id.end(),
                     [](unsigned char c) { return std::isalnum(c) || c == '-' || c == '_'; });
}

bool isDigits(std::string_view s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

// PREFIX DIGITS SUFFIX, as leg-3.png or frame-00012.png.
bool isNumbered(std::string_view name, std::string_view prefix, std::string_view suffix) {
  if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) ||
      !name.ends_with(suffix))
    return false;
  return isDigits(name.substr(prefix.size(), name.size() - prefix.size() - suffix.size()));
}

// A file name uavsim writes in the run folder itself (inFrames false) or in its frames/.
bool isOutputFileName(std::string_view name, bool inFrames) {
  if (inFrames) return isNumbered(name, "frame-", ".png");
  return std::find(kRecordNames.begin(), kRecordNames.end(), name) != kRecordNames.end() ||
         isNumbered(name, "leg-", ".png") || isUavFile(name, "track-", ".csv") ||
         isUavFile(name, "plans-", ".json");
}

// io::writeFileAtomically's hidden temporary of an output: .NAME.uavsim-PID.tmp.
bool isOutputTemporary(std::string_view name, bool inFrames) {
  if (!name.starts_with('.') || !name.ends_with(".tmp")) return false;
  const size_t mark = name.rfind(".uavsim-");
  if (mark == std::string_view::npos || mark < 1) return false;
  const std::string_view pid = name.substr(mark + 8, name.size() - mark - 8 - 4);
  return isDigits(pid) && isOutputFileName(name.substr(1, mark - 1), inFrames);
}

bool isOutput(std::string_view name, bool inFrames) {
  return isOutputFileName(name, inFrames) || isOutputTemporary(name, inFrames);
}

// The outputs among the files (not folders) directly inside `dir`, named `prefix` + name.
void collect(const fs::path& dir, bool inFrames, const std::string& prefix,
             std::vector<std::string>& out) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code type;
    if (it->is_directory(type)) continue;
    const std::string name = it->path().filename().string();
    if (isOutput(name, inFrames)) out.push_back(prefix + name);
  }
}

std::string reason(int err) {
  return std::strerror(err);
}

// The process id a lock file holds, or "" when it holds none yet.
std::string pidIn(int fd) {
  char text[32] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  std::string pid;
  for (ssize_t i = 0; i < n && std::isdigit(static_cast<unsigned char>(text[i])); ++i)
    pid += text[i];
  return pid;
}

}  // namespace

bool isRunOutputName(const std::string& relative) {
  const fs::path p = fs::path(relative).lexically_normal();
  const std::string parent = p.parent_path().generic_string();
  const std::string name = p.filename().string();
  if (parent.empty()) return isOutput(name, false);
  return parent == "frames" && isOutput(name, true);
}

std::vector<std::string> runOutputsIn(const std::string& dir) {
  std::vector<std::string> out;
  collect(dir, false, "", out);
  std::error_code ec;
  if (fs::is_directory(fs::path(dir) / "frames", ec))
    collect(fs::path(dir) / "frames", true, "frames/", out);
  std::sort(out.begin(), out.end());
  return out;
}

void removeRunOutputs(const std::string& dir) {
  std::vector<std::string> files = runOutputsIn(dir);
  std::stable_partition(files.begin(), files.end(),
                        [](const std::string& f) { return f == "summary.json"; });
  for (const std::string& f : files) {
    const std::string path = dir + "/" + f;
    if (::unlink(path.c_str()) != 0 && errno != ENOENT)
      throw OutputError(path + ": cannot remove this file of another run (" + reason(errno) + ")");
  }
  // Only when empty: a user's file in frames/ keeps it.
  ::rmdir((dir + "/frames").c_str());
}

RunFolderLock::RunFolderLock(const std::string& dir) : path_(dir + "/" + kRunLockName) {
  for (;;) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      throw OutputError(path_ + ": cannot open the run folder's lock file (" + reason(errno) + ")");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string pid = err == EWOULDBLOCK ? pidIn(fd_) : "";
      ::close(fd_);
      fd_ = -1;
      if (err != EWOULDBLOCK)
        throw OutputError(path_ + ": cannot lock the run folder (" + reason(err) + ")");
      throw OutputError("another uavsim is writing into " + dir +
                        (pid.empty() ? "" : " (pid " + pid + ")") +
                        ": a run folder takes one run at a time; wait for it to end, or choose "
                        "another --out");
    }
    // The lock file may have been removed by the run that held it between our open and our
    // lock: then the lock is on a file nobody else sees, and the one at the path is taken anew.
    struct stat held {
    }, named{};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 &&
        held.st_dev == named.st_dev && held.st_ino == named.st_ino)
      break;
    ::close(fd_);
  }
  // Should the process id not be written, the lock still holds: only a second run's message
  // lacks the id.
  const std::string pid = std::to_string(::getpid()) + "\n";
  [[maybe_unused]] const bool written =
      ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) == ssize_t(pid.size());
}

RunFolderLock::~RunFolderLock() {
  // Removed while still locked: a run waiting to open it takes the next one (see above).
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace uav::io
