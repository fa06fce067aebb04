#pragma once
/// Reading a whole input file (scenarios, campaign files, run folders, GIS layers).
#include <optional>
#include <string>

namespace uav::io {

/// The bytes of the regular file at `path`. Throws InputError "PATH: cannot read the file:
/// REASON", the reason as the system gives it ("No such file or directory", "Permission
/// denied") or "it is a directory".
std::string readWholeFile(const std::string& path);

/// The same, or nullopt where the file cannot be read: for probes, where a file that is not
/// (yet) there is an answer rather than a problem (a campaign run not finished).
std::optional<std::string> readFileIfPresent(const std::string& path);

}  // namespace uav::io
