#pragma once
/// Reading JSON documents with the path of every value at hand: parse with line:column errors,
/// typed getters that check ranges, and a record of unknown keys. Every problem is collected,
/// none is thrown, so a caller can report all of them at once.
#include <array>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace uav::io::json {

using Json = nlohmann::json;

/// The problems found in one source, each one line: "SOURCE: PATH: what is wrong".
class Problems {
 public:
  explicit Problems(std::string source) : source_(std::move(source)) {}

  /// Adds "SOURCE: PATH: what"; an empty path stands for the whole document, "(root)".
  void add(std::string_view path, std::string_view what);
  /// Adds "SOURCE:LINE:COLUMN: what", for problems located in the text rather than a value.
  void addAt(size_t line, size_t column, std::string_view what);
  /// Adds "SOURCE: what".
  void addGeneral(std::string_view what);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& list() const { return list_; }
  bool empty() const { return list_.empty(); }
  size_t size() const { return list_.size(); }

 private:
  std::string source_;
  std::vector<std::string> list_;
};

/// A closed, open or half-open interval a number must lie in; infinite ends mean no bound.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool loOpen = false;
  bool hiOpen = false;

  static Range any() { return {}; }
  static Range atLeast(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), false, false};
  }
  static Range above(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), true, false};
  }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  /// (lo, hi]
  static Range aboveUpTo(double lo, double hi) { return {lo, hi, true, false}; }

  bool contains(double x) const;
  /// "in [0, 1]", "> 0", ">= 0", "in (0, 180]"; empty for any().
  std::string describe() const;
};

enum class Presence { Optional, Required };

/// Shortest text that reads back as x: 4100, 0.25, 1e+10.
std::string formatNumber(double x);
/// "(x, y)" with formatNumber.
std::string formatPoint(double x, double y);
/// A short description of a value for messages: `a string ("abc")`, `an array of 3 elements`.
std::string describeValue(const Json& value);
/// Joins a path and a key: "a.b" (or "b" at the root).
std::string childPath(std::string_view path, std::string_view key);
/// Joins a path and an index: "a[3]".
std::string indexPath(std::string_view path, size_t index);
/// Edit (Levenshtein) distance, case-insensitive.
size_t editDistance(std::string_view a, std::string_view b);
/// The candidate closest to word when close enough to be a likely typo; empty otherwise.
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);
/// `"a", "b", "c"`
std::string quotedList(const std::vector<std::string>& words);

/// Parses JSON text. On a syntax error adds one problem "SOURCE:LINE:COLUMN: invalid JSON: ..."
/// and returns nullopt. Duplicate keys in an object (which JSON readers silently resolve to
/// the last) are reported with their path; the document is still returned.
std::optional<Json> parseJson(const std::string& text, Problems& problems);

/// The 1-based line and column of the character at byte offset `offset` of text.
std::pair<size_t, size_t> lineColumn(std::string_view text, size_t offset);

/// Free readers for a single value at a path; report and return nullopt on a problem.
std::optional<double> readNumber(const Json& value, const std::string& path, Problems& problems,
                                 Range range = Range::any());
std::optional<int64_t> readInteger(const Json& value, const std::string& path, Problems& problems,
                                   int64_t lo, int64_t hi);
std::optional<std::string> readString(const Json& value, const std::string& path,
                                      Problems& problems, bool nonEmpty);
/// A point [x, y] of two finite numbers; `unit` names it in messages ("km").
std::optional<std::array<double, 2>> readPoint(const Json& value, const std::string& path,
                                               Problems& problems, std::string_view unit);

/// Reads the members of one JSON object. Every getter declares its key as known; finish()
/// then reports each member that no getter asked for as an unknown key, with a "did you mean"
/// suggestion among the known keys, and each missing required key (hinting at an unknown key
/// that may be its misspelling). Call finish() on every valid reader. When the value is not an
/// object, the constructor reports it once and the getters return nothing without further messages.
class ObjectReader {
 public:
  ObjectReader(const Json& value, std::string path, Problems& problems);

  bool valid() const { return object_ != nullptr; }
  const std::string& path() const { return path_; }
  std::string pathOf(std::string_view key) const { return childPath(path_, key); }
  Problems& problems() const { return *problems_; }

  /// Declares key known; true when present.
  bool has(std::string_view key);
  /// Declares key known; the member, or nullptr (reported when Required).
  const Json* get(std::string_view key, Presence presence, std::string_view expected);

  std::optional<double> number(std::string_view key, Presence presence, Range range = Range::any());
  std::optional<int64_t> integer(std::string_view key, Presence presence, int64_t lo,
                                 int64_t hi = std::numeric_limits<int64_t>::max());
  std::optional<bool> boolean(std::string_view key, Presence presence);
  std::optional<std::string> string(std::string_view key, Presence presence, bool nonEmpty = false);
  std::optional<std::array<double, 2>> point(std::string_view key, Presence presence,
                                             std::string_view unit = "km");
  /// A string that must be one of options.
  std::optional<std::string> choice(std::string_view key, Presence presence,
                                    const std::vector<std::string>& options);
  /// A nested object, or nullopt when absent (reported when Required).
  std::optional<ObjectReader> object(std::string_view key, Presence presence);
  /// An array member, or nullptr when absent (reported when Required) or not an array.
  const Json* array(std::string_view key, Presence presence, std::string_view expected);

  /// Reports the unknown and the missing required keys. Call once, after reading.
  void finish();

 private:
  const Json* object_ = nullptr;
  std::string path_;
  Problems* problems_;
  std::vector<std::string> known_;  ///< in declaration order, for messages
  std::vector<std::pair<std::string, std::string>> missing_;  ///< required: key, expected
};

}  // namespace uav::io::json
