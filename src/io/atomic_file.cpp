#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

namespace uav::io {
namespace {

std::string reason(int err) { return std::strerror(err); }

// Writes everything, retrying short writes and signals; false with errno on failure.
bool writeAll(int fd, const char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

[[noreturn]] void fail(const std::string& path, const std::string& what, int err) {
  const bool full = err == ENOSPC || err == EFBIG || err == EDQUOT;
  throw OutputError(path + ": " + what + " (" + reason(err) + (full ? ": disk full?" : "") + ")");
}

// Writes everything into fd; on failure closes it and throws naming `path`.
void writeOrThrow(int fd, const std::string& path, const char* data, size_t size) {
  if (writeAll(fd, data, size)) return;
  const int err = errno;
  ::close(fd);
  fail(path, "write failed", err);
}

void closeOrThrow(int fd, const std::string& path) {
  if (::close(fd) != 0) fail(path, "write failed", errno);
}

// The hidden name a new file takes before the rename over the old one.
std::string hiddenTemp(const std::filesystem::path& dir, const std::filesystem::path& target) {
  return (dir / ("." + target.filename().string() + ".uavsim-" + std::to_string(::getpid()) +
                 ".tmp"))
      .string();
}

void renameOrThrow(const std::string& tmp, const std::string& path) {
  if (::rename(tmp.c_str(), path.c_str()) == 0) return;
  const int err = errno;
  ::unlink(tmp.c_str());
  fail(path, "cannot put the new file in place", err);
}

// The named way: the hidden temporary, written whole, renamed over the path.
void writeNamed(const std::string& path, const std::string& tmp, const char* data, size_t size) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "cannot open for writing", errno);
  try {
    writeOrThrow(fd, path, data, size);
    closeOrThrow(fd, path);
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
  renameOrThrow(tmp, path);
}

}  // namespace

void writeFileAtomically(const std::string& path, const void* bytes, size_t size) {
  const char* data = static_cast<const char*>(bytes);
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    throw OutputError(path + ": is a folder, expected a file");
  }
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    // A device or a pipe (/dev/null, /dev/stdout, /dev/full): there is nothing to replace.
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) fail(path, "cannot open for writing", errno);
    writeOrThrow(fd, path, data, size);
    closeOrThrow(fd, path);
    return;
  }
  const std::filesystem::path target(path);
  const std::filesystem::path dir =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  const std::string tmp = hiddenTemp(dir, target);

  // An unnamed file, linked in only when whole.
  const int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
  if (fd >= 0) {
    writeOrThrow(fd, path, data, size);
    const std::string self = "/proc/self/fd/" + std::to_string(fd);
    // linkat refuses an existing name; a file being replaced gets the hidden name first, then
    // the rename puts it in place in one step.
    if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, path.c_str(), AT_SYMLINK_FOLLOW) == 0) {
      closeOrThrow(fd, path);
      return;
    }
    bool linked = false;
    if (errno == EEXIST) {
      ::unlink(tmp.c_str());  // ours: a leftover of a killed run with this process id
      linked = ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, tmp.c_str(), AT_SYMLINK_FOLLOW) == 0;
    }
    ::close(fd);
    // Without /proc, or on a file system that links no unnamed files: the named way below.
    if (!linked) return writeNamed(path, tmp, data, size);
  } else {
    return writeNamed(path, tmp, data, size);
  }
  renameOrThrow(tmp, path);
}

void ensureDirectory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw OutputError(dir + ": cannot create the output folder (" +
                      (ec ? ec.message() : std::string("not a folder")) + ")");
  }
}

}  // namespace uav::io
