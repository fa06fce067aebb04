#pragma once
/// Files that appear whole: written under a temporary name in the same folder, then renamed.
#include <stdexcept>
#include <string>

namespace uav::sim {

/// An output that cannot be written (a folder that cannot be made, a file that cannot be
/// opened, written or renamed into place): bad input on the command line, exit status 2. The
/// message starts with the path.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `content` to `path` atomically (temporary file + rename). Throws OutputError naming
/// the path when it cannot.
void writeFileAtomically(const std::string& path, const std::string& content);

/// Creates `dir` and its parents when missing. Throws OutputError naming it on failure.
void ensureDirectory(const std::string& dir);

}  // namespace uav::sim
