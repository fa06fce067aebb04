#pragma once
/// A JSON document written piece by piece, for outputs too large to hold as one nlohmann::json
/// (plans.json, `plan --json --roadmap`; docs/run-output.md).
#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace uav::sim {

/// Writes one JSON value to a sink piece by piece (objects and arrays opened and closed, their
/// members and elements given one at a time), byte for byte as nlohmann::json::dump(indent)
/// writes the whole document. nlohmann keeps an object's keys sorted, so members must come in
/// increasing key order: a key out of order throws std::logic_error, as does a misplaced call
/// (a value in an object without its key, end() with nothing open).
class JsonStreamWriter {
 public:
  using Sink = std::function<void(std::string_view)>;

  /// indent < 0: compact, as dump(); otherwise indented by that many spaces, as dump(indent).
  explicit JsonStreamWriter(Sink sink, int indent = -1);

  /// Opens an object: the document itself, an array's next element, or the value of key().
  void beginObject();
  /// Opens an array, in the same places.
  void beginArray();
  /// The next member's key in the open object; its value (value(), beginObject() or
  /// beginArray()) comes next.
  void key(std::string_view name);
  /// A whole value, in the same places as beginObject().
  void value(const nlohmann::json& v);
  /// Every member of `object` (a JSON object), in its (sorted) order.
  void members(const nlohmann::json& object);
  /// Closes the innermost open object or array.
  void end();

 private:
  struct Level {
    bool object = false;
    size_t count = 0;     ///< members or elements written
    std::string lastKey;  ///< an object's last key, to keep the order
  };
  void beforeValue();
  void beforeElement(Level& level);
  void newLine(size_t depth);
  void open(bool object);

  Sink sink_;
  int indent_;
  std::vector<Level> levels_;
  bool afterKey_ = false;
};

}  // namespace uav::sim
