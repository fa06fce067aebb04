#pragma once
/// Files that appear whole: written under a temporary name in the same folder, then renamed.
#include <string>

namespace uav::sim {

/// Writes `content` to `path` atomically (temporary file + rename). Throws std::runtime_error
/// naming the path when it cannot.
void writeFileAtomically(const std::string& path, const std::string& content);

/// Creates `dir` and its parents when missing. Throws std::runtime_error naming it on failure.
void ensureDirectory(const std::string& dir);

}  // namespace uav::sim
