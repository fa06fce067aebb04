#include "io/read_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/errors.h"

namespace uav::io {
namespace {

/// The file's bytes, or "" with `why` set.
std::string readOrSayWhy(const std::string& path, std::string& why) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {  // it opens, but cannot be read
    why = "it is a directory";
    return "";
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = std::strerror(errno);
    return "";
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    why = std::strerror(errno);
    return "";
  }
  return text.str();
}

}  // namespace

std::string readWholeFile(const std::string& path) {
  std::string why;
  std::string text = readOrSayWhy(path, why);
  if (!why.empty()) throw InputError({path + ": cannot read the file: " + why});
  return text;
}

std::optional<std::string> readFileIfPresent(const std::string& path) {
  std::string why;
  std::string text = readOrSayWhy(path, why);
  if (!why.empty()) return std::nullopt;
  return text;
}

}  // namespace uav::io
