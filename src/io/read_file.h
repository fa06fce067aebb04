#pragma once
/// Reading a whole input file (campaign files, run folders, GIS layers).
#include <optional>
#include <string>

namespace uav::io {

/// The bytes of the regular file at `path`, or nullopt when it cannot be opened or read (no
/// such file, a folder, no permission). Callers say what was wrong in their own terms.
std::optional<std::string> readWholeFile(const std::string& path);

}  // namespace uav::io
