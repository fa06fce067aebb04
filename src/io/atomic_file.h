#pragma once
/// Output files that appear whole or not at all, even if the process is killed mid-write.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include "io/errors.h"

namespace uav::io {

/// Writes `size` bytes to `path` so that the path holds either its old content or all of the
/// new one, never a part. The bytes go to an unnamed file in the same folder (O_TMPFILE), which
/// is given a name only once complete: a killed process leaves nothing behind. Where the file
/// system has no unnamed files, a hidden temporary `.NAME.uavsim-PID.tmp` is renamed instead
/// (no user's file is ever written to or removed). A path that is a device, not a regular file
/// (/dev/null, /dev/stdout), is written directly. Throws OutputError naming the path.
void writeFileAtomically(const std::string& path, const void* data, size_t size);
inline void writeFileAtomically(const std::string& path, const std::string& content) {
  writeFileAtomically(path, content.data(), content.size());
}

/// An output file written piece by piece, with writeFileAtomically's guarantee: the path holds
/// its old content (or nothing) until commit() puts all of the new content in place in one step.
/// The pieces go to the same unnamed file (or hidden temporary) as writeFileAtomically's, through
/// a buffer of 1 MiB, so a file of any size is written in bounded memory. A writer destroyed
/// without commit() (an exception while the content is made) leaves nothing behind. Every
/// failure throws OutputError naming the path; after one, the writer is spent.
class AtomicFileWriter {
 public:
  /// Opens the unnamed file (or the device) for `path`. Throws OutputError naming it.
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  /// Appends `size` bytes.
  void write(const void* data, size_t size);
  void write(std::string_view text) { write(text.data(), text.size()); }
  /// Puts the whole file in place (or, for a device, flushes and closes it).
  void commit();

 private:
  enum class Mode { Device, Unnamed, Named };
  void writeNow(const void* data, size_t size);
  void flush();
  void openNamed();
  void copyIntoNamed();
  void abandon() noexcept;
  [[noreturn]] void failAndAbandon(const std::string& what, int err);

  std::string path_;
  std::string tmp_;  ///< the hidden temporary's name (named mode, and replacing in unnamed mode)
  Mode mode_ = Mode::Unnamed;
  int fd_ = -1;  ///< -1 once committed or abandoned
  std::string buffer_;
};

/// Creates `dir` and its parents when missing. Throws OutputError naming it on failure.
void ensureDirectory(const std::string& dir);

}  // namespace uav::io
