#include "io/json/json_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>
#include <unordered_set>

namespace uav::io::json {

// ---------------------------------------------------------------------------------------------
// Problems

void Problems::add(std::string_view path, std::string_view what) {
  std::string line = source_;
  line += ": ";
  line += path.empty() ? std::string_view("(root)") : path;
  line += ": ";
  line += what;
  list_.push_back(std::move(line));
}

void Problems::addAt(size_t line, size_t column, std::string_view what) {
  list_.push_back(source_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                  std::string(what));
}

void Problems::addGeneral(std::string_view what) {
  list_.push_back(source_ + ": " + std::string(what));
}

// ---------------------------------------------------------------------------------------------
// Ranges and formatting

bool Range::contains(double x) const {
  const bool aboveLo = loOpen ? x > lo : x >= lo;
  const bool belowHi = hiOpen ? x < hi : x <= hi;
  return aboveLo && belowHi;
}

std::string Range::describe() const {
  const bool hasLo = std::isfinite(lo);
  const bool hasHi = std::isfinite(hi);
  if (hasLo && hasHi) {
    return std::string("in ") + (loOpen ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
           (hiOpen ? ")" : "]");
  }
  if (hasLo) return std::string(loOpen ? "> " : ">= ") + formatNumber(lo);
  if (hasHi) return std::string(hiOpen ? "< " : "<= ") + formatNumber(hi);
  return {};
}

std::string formatNumber(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  // Whole numbers in plain digits (100000, not 1e+05); the rest in their shortest exact form.
  const bool whole = std::floor(x) == x && std::fabs(x) < 1e15;
  const auto result = whole ? std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed)
                            : std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, result.ptr);
}

std::string formatPoint(double x, double y) {
  return "(" + formatNumber(x) + ", " + formatNumber(y) + ")";
}

namespace {

constexpr size_t kMaxShownString = 40;

std::string numberText(const Json& value) {
  if (value.is_number_integer() || value.is_number_unsigned()) return value.dump();
  return formatNumber(value.get<double>());
}

std::string expectedNumber(const Range& range) {
  const std::string bound = range.describe();
  return bound.empty() ? "a number" : "a number " + bound;
}

std::string expectedInteger(int64_t lo, int64_t hi) {
  if (hi == std::numeric_limits<int64_t>::max()) return "an integer >= " + std::to_string(lo);
  return "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

std::string expectedPoint(std::string_view unit) {
  return "a point [x, y] in " + std::string(unit);
}

void reportType(Problems& problems, const std::string& path, std::string_view expected,
                const Json& value) {
  problems.add(path, "expected " + std::string(expected) + ", got " + describeValue(value));
}

char lower(char c) {
  return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
}

}  // namespace

std::string describeValue(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "the number " + numberText(value);
    case Json::value_t::string: {
      std::string s = value.get<std::string>();
      if (s.size() > kMaxShownString) s = s.substr(0, kMaxShownString) + "...";
      return "a string (\"" + s + "\")";
    }
    case Json::value_t::array:
      return "an array of " + std::to_string(value.size()) +
             (value.size() == 1 ? " element" : " elements");
    case Json::value_t::object:
      return "an object";
    default:
      return "an unsupported value";
  }
}

std::string childPath(std::string_view path, std::string_view key) {
  if (path.empty()) return std::string(key);
  std::string out(path);
  out += '.';
  out += key;
  return out;
}

std::string indexPath(std::string_view path, size_t index) {
  return std::string(path) + "[" + std::to_string(index) + "]";
}

size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      const size_t substitute = diagonal + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      row[j] = std::min({up + 1, row[j - 1] + 1, substitute});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates) {
  // A typo: up to a third of the word's letters wrong (at least one, at most three).
  const size_t limit = std::clamp<size_t>(word.size() / 3, 1, 3);
  std::string best;
  size_t bestDistance = limit + 1;
  for (const auto& candidate : candidates) {
    const size_t d = editDistance(word, candidate);
    if (d < bestDistance) {
      bestDistance = d;
      best = candidate;
    }
  }
  if (!best.empty()) return best;
  // A unit suffix missing or extra: "rho0" for "rho0_km", "heading_deg" for "heading".
  auto suffixed = [](std::string_view longer, std::string_view shorter) {
    return longer.size() > shorter.size() + 1 && longer.substr(0, shorter.size()) == shorter &&
           longer[shorter.size()] == '_';
  };
  for (const auto& candidate : candidates) {
    if (suffixed(candidate, word) || suffixed(word, candidate)) return candidate;
  }
  return {};
}

std::string quotedList(const std::vector<std::string>& words) {
  std::string out;
  for (size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += ", ";
    out += "\"" + words[i] + "\"";
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Parsing

std::pair<size_t, size_t> lineColumn(std::string_view text, size_t offset) {
  const size_t end = std::min(offset, text.size());
  size_t line = 1;
  size_t lineStart = 0;
  for (size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  }
  return {line, offset - lineStart + 1};
}

namespace {

/// The parser's SAX events, forwarded to nlohmann's own DOM builder, followed to know the path
/// of each key and to record repeated keys. (Not Json::parse with a callback: nlohmann 3.11's
/// callback parser scans the enclosing array at every object's end, which made a file of
/// 100,000 threats take seconds: O(N^2).)
class DuplicateKeyTracker {
 public:
  using Dom = nlohmann::detail::json_sax_dom_parser<Json>;
  explicit DuplicateKeyTracker(Json& result) : dom_(result) {}

  bool null() { return value(dom_.null()); }
  bool boolean(bool v) { return value(dom_.boolean(v)); }
  bool number_integer(Json::number_integer_t v) { return value(dom_.number_integer(v)); }
  bool number_unsigned(Json::number_unsigned_t v) { return value(dom_.number_unsigned(v)); }
  bool number_float(Json::number_float_t v, const Json::string_t& s) {
    return value(dom_.number_float(v, s));
  }
  bool string(Json::string_t& v) { return value(dom_.string(v)); }
  bool binary(Json::binary_t& v) { return value(dom_.binary(v)); }
  bool start_object(std::size_t n) {
    stack_.push_back(Frame{false, 0, {}, {}, {}});
    return dom_.start_object(n);
  }
  bool key(Json::string_t& k) {
    Frame& top = stack_.back();
    top.key = k;
    if (!top.insert(k)) duplicates_.push_back(currentPath());
    return dom_.key(k);
  }
  bool end_object() {
    stack_.pop_back();
    return value(dom_.end_object());
  }
  bool start_array(std::size_t n) {
    stack_.push_back(Frame{true, 0, {}, {}, {}});
    return dom_.start_array(n);
  }
  bool end_array() {
    stack_.pop_back();
    return value(dom_.end_array());
  }
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& token, const Exception& e) {
    return dom_.parse_error(position, token, e);  // throws e, as Json::parse would
  }

  /// Paths of the repeated keys, in document order.
  const std::vector<std::string>& duplicates() const { return duplicates_; }

 private:
  struct Frame {
    bool isArray;
    size_t index;     ///< of the current element, in an array
    std::string key;  ///< the current key, in an object
    // The keys seen: a short list searched in turn (objects have a few keys), a hash set once
    // an object has many (so that no input makes this quadratic).
    std::vector<std::string> few;
    std::unordered_set<std::string> many;
    bool insert(const std::string& k) {
      if (many.empty()) {
        if (std::find(few.begin(), few.end(), k) != few.end()) return false;
        few.push_back(k);
        if (few.size() > 16) many.insert(few.begin(), few.end());
        return true;
      }
      return many.insert(k).second;
    }
  };

  /// An element of the enclosing array is complete.
  bool value(bool keepGoing) {
    if (!stack_.empty() && stack_.back().isArray) ++stack_.back().index;
    return keepGoing;
  }

  std::string currentPath() const {
    std::string path;
    for (const auto& frame : stack_) {
      path = frame.isArray ? indexPath(path, frame.index) : childPath(path, frame.key);
    }
    return path;
  }

  Dom dom_;
  std::vector<Frame> stack_;
  std::vector<std::string> duplicates_;
};

/// nlohmann's message without its "[json.exception...] parse error at line L, column C: " head.
std::string parseErrorText(const std::string& what) {
  const size_t head = what.find("parse error");
  if (head != std::string::npos) {
    const size_t colon = what.find(": ", head);
    if (colon != std::string::npos) return what.substr(colon + 2);
  }
  const size_t bracket = what.find("] ");
  return bracket == std::string::npos ? what : what.substr(bracket + 2);
}

/// nlohmann places an error at the last character it read, which for an unexpected string or
/// number is the end of that token; editors want its start.
size_t tokenStart(std::string_view text, size_t offset, std::string_view message) {
  if (offset >= text.size()) return offset;
  if (message.find("unexpected string literal") != std::string_view::npos && text[offset] == '"') {
    for (size_t i = offset; i-- > 0;) {
      if (text[i] == '"' && (i == 0 || text[i - 1] != '\\')) return i;
    }
  }
  if (message.find("unexpected number literal") != std::string_view::npos) {
    size_t i = offset;
    while (i > 0 &&
           std::string_view("0123456789+-.eE").find(text[i - 1]) != std::string_view::npos) {
      --i;
    }
    return i;
  }
  return offset;
}

}  // namespace

std::optional<Json> parseJson(const std::string& text, Problems& problems) {
  try {
    Json document;
    DuplicateKeyTracker tracker(document);
    Json::sax_parse(text, &tracker);
    // Reported only for valid JSON, so that a syntax error stands alone.
    for (const auto& path : tracker.duplicates()) {
      problems.add(path, "duplicate key; each key may appear only once in an object");
    }
    return document;
  } catch (const Json::parse_error& e) {
    // e.byte counts the characters read, the offending one included.
    const std::string message = parseErrorText(e.what());
    const size_t offset = tokenStart(text, e.byte == 0 ? 0 : e.byte - 1, message);
    const auto [line, column] = lineColumn(text, offset);
    problems.addAt(line, column, "invalid JSON: " + message);
  } catch (const Json::out_of_range& e) {
    // A number too large for a double ("1e999"): point at it when the text shows where.
    std::string what = parseErrorText(e.what());
    const size_t open = what.find('\'');
    const size_t close = open == std::string::npos ? open : what.find('\'', open + 1);
    const size_t at = close == std::string::npos
                          ? std::string::npos
                          : text.find(what.substr(open + 1, close - open - 1));
    if (at != std::string::npos) {
      const auto [line, column] = lineColumn(text, at);
      problems.addAt(line, column, "invalid JSON: " + what);
    } else {
      problems.addGeneral("invalid JSON: " + what);
    }
  } catch (const Json::exception& e) {
    problems.addGeneral("invalid JSON: " + parseErrorText(e.what()));
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Single values

std::optional<double> readNumber(const Json& value, const std::string& path, Problems& problems,
                                 Range range) {
  if (!value.is_number()) {
    reportType(problems, path, expectedNumber(range), value);
    return std::nullopt;
  }
  const double x = value.get<double>();
  if (!std::isfinite(x)) {
    problems.add(path,
                 numberText(value) + " is not a finite number, expected " + expectedNumber(range));
    return std::nullopt;
  }
  if (!range.contains(x)) {
    problems.add(path, numberText(value) + " is out of range, expected " + expectedNumber(range));
    return std::nullopt;
  }
  return x;
}

std::optional<int64_t> readInteger(const Json& value, const std::string& path, Problems& problems,
                                   int64_t lo, int64_t hi) {
  const std::string expected = expectedInteger(lo, hi);
  if (!value.is_number()) {
    reportType(problems, path, expected, value);
    return std::nullopt;
  }
  if (value.is_number_integer() && !value.is_number_unsigned()) {
    const auto n = value.get<int64_t>();
    if (n < lo || n > hi) {
      problems.add(path, numberText(value) + " is out of range, expected " + expected);
      return std::nullopt;
    }
    return n;
  }
  // Unsigned beyond int64, or a float: "2e4" is a whole number written as a float.
  const double x = value.get<double>();
  if (!std::isfinite(x) || std::floor(x) != x) {
    problems.add(path, numberText(value) + " is not an integer, expected " + expected);
    return std::nullopt;
  }
  if (x < static_cast<double>(lo) || x > static_cast<double>(hi) || x >= 0x1p63) {
    problems.add(path, numberText(value) + " is out of range, expected " + expected);
    return std::nullopt;
  }
  return static_cast<int64_t>(x);
}

std::optional<std::string> readString(const Json& value, const std::string& path,
                                      Problems& problems, bool nonEmpty) {
  const char* expected = nonEmpty ? "a non-empty string" : "a string";
  if (!value.is_string()) {
    reportType(problems, path, expected, value);
    return std::nullopt;
  }
  std::string s = value.get<std::string>();
  if (nonEmpty && s.empty()) {
    problems.add(path, "is empty, expected a non-empty string");
    return std::nullopt;
  }
  return s;
}

std::optional<std::array<double, 2>> readPoint(const Json& value, const std::string& path,
                                               Problems& problems, std::string_view unit) {
  if (!value.is_array() || value.size() != 2) {
    reportType(problems, path, expectedPoint(unit), value);
    return std::nullopt;
  }
  const auto x = readNumber(value[0], indexPath(path, 0), problems);
  const auto y = readNumber(value[1], indexPath(path, 1), problems);
  if (!x || !y) return std::nullopt;
  return std::array<double, 2>{*x, *y};
}

// ---------------------------------------------------------------------------------------------
// Objects

ObjectReader::ObjectReader(const Json& value, std::string path, Problems& problems)
    : path_(std::move(path)), problems_(&problems) {
  if (value.is_object()) {
    object_ = &value;
  } else {
    reportType(problems, path_, "an object", value);
  }
}

bool ObjectReader::has(std::string_view key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
  return object_ != nullptr && object_->contains(key);
}

const Json* ObjectReader::get(std::string_view key, Presence presence, std::string_view expected) {
  if (!has(key)) {
    if (object_ != nullptr && presence == Presence::Required) {
      // Reported by finish(), once the unknown keys are known: one of them may be a typo of it.
      missing_.emplace_back(std::string(key), std::string(expected));
    }
    return nullptr;
  }
  return &object_->find(key).value();
}

std::optional<double> ObjectReader::number(std::string_view key, Presence presence, Range range) {
  const Json* value = get(key, presence, expectedNumber(range));
  if (value == nullptr) return std::nullopt;
  return readNumber(*value, pathOf(key), *problems_, range);
}

std::optional<int64_t> ObjectReader::integer(std::string_view key, Presence presence, int64_t lo,
                                             int64_t hi) {
  const Json* value = get(key, presence, expectedInteger(lo, hi));
  if (value == nullptr) return std::nullopt;
  return readInteger(*value, pathOf(key), *problems_, lo, hi);
}

std::optional<bool> ObjectReader::boolean(std::string_view key, Presence presence) {
  const Json* value = get(key, presence, "true or false");
  if (value == nullptr) return std::nullopt;
  if (!value->is_boolean()) {
    reportType(*problems_, pathOf(key), "true or false", *value);
    return std::nullopt;
  }
  return value->get<bool>();
}

std::optional<std::string> ObjectReader::string(std::string_view key, Presence presence,
                                                bool nonEmpty) {
  const Json* value = get(key, presence, nonEmpty ? "a non-empty string" : "a string");
  if (value == nullptr) return std::nullopt;
  return readString(*value, pathOf(key), *problems_, nonEmpty);
}

std::optional<std::array<double, 2>> ObjectReader::point(std::string_view key, Presence presence,
                                                         std::string_view unit) {
  const Json* value = get(key, presence, expectedPoint(unit));
  if (value == nullptr) return std::nullopt;
  return readPoint(*value, pathOf(key), *problems_, unit);
}

std::optional<std::string> ObjectReader::choice(std::string_view key, Presence presence,
                                                const std::vector<std::string>& options) {
  const std::string expected = "one of " + quotedList(options);
  const Json* value = get(key, presence, expected);
  if (value == nullptr) return std::nullopt;
  if (!value->is_string()) {
    reportType(*problems_, pathOf(key), expected, *value);
    return std::nullopt;
  }
  std::string s = value->get<std::string>();
  if (std::find(options.begin(), options.end(), s) != options.end()) return s;
  std::string what = "\"" + s + "\" is not allowed, expected " + expected;
  const std::string suggestion = closestMatch(s, options);
  if (!suggestion.empty()) what += " (did you mean \"" + suggestion + "\"?)";
  problems_->add(pathOf(key), what);
  return std::nullopt;
}

std::optional<ObjectReader> ObjectReader::object(std::string_view key, Presence presence) {
  const Json* value = get(key, presence, "an object");
  if (value == nullptr) return std::nullopt;
  ObjectReader child(*value, pathOf(key), *problems_);
  if (!child.valid()) return std::nullopt;
  return child;
}

const Json* ObjectReader::array(std::string_view key, Presence presence,
                                std::string_view expected) {
  const Json* value = get(key, presence, expected);
  if (value == nullptr) return nullptr;
  if (!value->is_array()) {
    reportType(*problems_, pathOf(key), expected, *value);
    return nullptr;
  }
  return value;
}

void ObjectReader::finish() {
  if (object_ == nullptr) return;
  // nlohmann::json objects are std::map: keys come in sorted order, so messages are stable.
  std::vector<std::string> unknown;
  for (const auto& [key, value] : object_->items()) {
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    unknown.push_back(key);
    std::string what = "unknown key";
    const std::string suggestion = closestMatch(key, known_);
    if (!suggestion.empty()) {
      what += " (did you mean \"" + suggestion + "\"?)";
    } else if (!known_.empty()) {
      what += " (expected one of " + quotedList(known_) + ")";
    }
    problems_->add(pathOf(key), what);
  }
  for (const auto& [key, expected] : missing_) {
    std::string what = "required key is missing, expected " + expected;
    const std::string typo = closestMatch(key, unknown);
    if (!typo.empty()) what += " (is \"" + typo + "\" a misspelling of it?)";
    problems_->add(pathOf(key), what);
  }
  missing_.clear();
}

}  // namespace uav::io::json
