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
#include <utility>

namespace uav::io {
namespace {

std::string reason(int err) {
  return std::strerror(err);
}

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

void closeOrThrow(int fd, const std::string& path) {
  if (::close(fd) != 0) fail(path, "write failed", errno);
}

// The hidden name a new file takes before the rename over the old one.
std::string hiddenTemp(const std::filesystem::path& dir, const std::filesystem::path& target) {
  return (dir /
          ("." + target.filename().string() + ".uavsim-" + std::to_string(::getpid()) + ".tmp"))
      .string();
}

void renameOrThrow(const std::string& tmp, const std::string& path) {
  if (::rename(tmp.c_str(), path.c_str()) == 0) return;
  const int err = errno;
  ::unlink(tmp.c_str());
  fail(path, "cannot put the new file in place", err);
}

constexpr size_t kBufferBytes = size_t(1) << 20;

}  // namespace

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
  struct stat st {};
  if (::stat(path_.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    throw OutputError(path_ + ": is a folder, expected a file");
  }
  if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    // A device or a pipe (/dev/null, /dev/stdout, /dev/full): there is nothing to replace.
    mode_ = Mode::Device;
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) fail(path_, "cannot open for writing", errno);
    return;
  }
  const std::filesystem::path target(path_);
  const std::filesystem::path dir =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  tmp_ = hiddenTemp(dir, target);
  // An unnamed file, linked in only when whole. Readable too: where it cannot be linked in, its
  // content is copied into the hidden temporary instead.
  fd_ = ::open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0644);
  if (fd_ >= 0) return;
  openNamed();
}

AtomicFileWriter::~AtomicFileWriter() {
  abandon();
}

void AtomicFileWriter::write(const void* data, size_t size) {
  if (fd_ < 0) throw OutputError(path_ + ": write after the file was finished or failed");
  if (buffer_.size() + size <= kBufferBytes) {
    buffer_.append(static_cast<const char*>(data), size);
    return;
  }
  flush();
  if (size >= kBufferBytes) {
    writeNow(data, size);
  } else {
    buffer_.append(static_cast<const char*>(data), size);
  }
}

void AtomicFileWriter::commit() {
  if (fd_ < 0) throw OutputError(path_ + ": commit after the file was finished or failed");
  flush();
  if (mode_ != Mode::Unnamed) {
    const int fd = std::exchange(fd_, -1);
    if (::close(fd) != 0) {
      const int err = errno;
      if (mode_ == Mode::Named) ::unlink(tmp_.c_str());
      fail(path_, "write failed", err);
    }
    if (mode_ == Mode::Named) renameOrThrow(tmp_, path_);
    return;
  }
  const std::string self = "/proc/self/fd/" + std::to_string(fd_);
  // linkat refuses an existing name; a file being replaced gets the hidden name first, then
  // the rename puts it in place in one step.
  if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, path_.c_str(), AT_SYMLINK_FOLLOW) == 0) {
    closeOrThrow(std::exchange(fd_, -1), path_);
    return;
  }
  bool linked = false;
  if (errno == EEXIST) {
    ::unlink(tmp_.c_str());  // ours: a leftover of a killed run with this process id
    linked = ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, tmp_.c_str(), AT_SYMLINK_FOLLOW) == 0;
  }
  // Without /proc, or on a file system that links no unnamed files: the named way.
  if (!linked) copyIntoNamed();
  ::close(std::exchange(fd_, -1));
  renameOrThrow(tmp_, path_);
}

void AtomicFileWriter::writeNow(const void* data, size_t size) {
  if (!writeAll(fd_, static_cast<const char*>(data), size)) failAndAbandon("write failed", errno);
}

void AtomicFileWriter::flush() {
  if (buffer_.empty()) return;
  writeNow(buffer_.data(), buffer_.size());
  buffer_.clear();
}

void AtomicFileWriter::openNamed() {
  mode_ = Mode::Named;
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(path_, "cannot open for writing", errno);
}

// The unnamed file's whole content into the hidden temporary, which is then closed.
void AtomicFileWriter::copyIntoNamed() {
  const int out = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0) failAndAbandon("cannot open for writing", errno);
  std::string chunk(kBufferBytes, '\0');
  for (off_t at = 0;;) {
    const ssize_t n = ::pread(fd_, chunk.data(), chunk.size(), at);
    if (n < 0 && errno == EINTR) continue;
    if (n == 0) break;
    if (n < 0 || !writeAll(out, chunk.data(), size_t(n))) {
      const int err = errno;
      ::close(out);
      ::unlink(tmp_.c_str());
      failAndAbandon("write failed", err);
    }
    at += n;
  }
  if (::close(out) != 0) {
    const int err = errno;
    ::unlink(tmp_.c_str());
    failAndAbandon("write failed", err);
  }
}

void AtomicFileWriter::abandon() noexcept {
  if (fd_ < 0) return;
  ::close(std::exchange(fd_, -1));
  if (mode_ == Mode::Named) ::unlink(tmp_.c_str());
}

void AtomicFileWriter::failAndAbandon(const std::string& what, int err) {
  abandon();
  fail(path_, what, err);
}

void writeFileAtomically(const std::string& path, const void* bytes, size_t size) {
  AtomicFileWriter file(path);
  file.write(bytes, size);
  file.commit();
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
