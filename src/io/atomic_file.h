#pragma once
/// Output files that appear whole or not at all, even if the process is killed mid-write.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace uav::io {

/// An output that cannot be written (a folder that cannot be made, a file that cannot be
/// opened, written or put into place, a full disk): bad input on the command line, exit status
/// 2. The message starts with the path.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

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

/// Creates `dir` and its parents when missing. Throws OutputError naming it on failure.
void ensureDirectory(const std::string& dir);

}  // namespace uav::io
