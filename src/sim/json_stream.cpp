#include "sim/json_stream.h"

#include <stdexcept>
#include <utility>

namespace uav::sim {

JsonStreamWriter::JsonStreamWriter(Sink sink, int indent)
    : sink_(std::move(sink)), indent_(indent) {}

void JsonStreamWriter::beginObject() {
  open(true);
}

void JsonStreamWriter::beginArray() {
  open(false);
}

void JsonStreamWriter::key(std::string_view name) {
  if (levels_.empty() || !levels_.back().object || afterKey_)
    throw std::logic_error("JsonStreamWriter: a key outside an object, or two keys in a row");
  Level& level = levels_.back();
  if (level.count > 0 && name <= level.lastKey)
    throw std::logic_error("JsonStreamWriter: key \"" + std::string(name) + "\" after \"" +
                           level.lastKey + "\": keys must come in increasing order");
  level.lastKey = name;
  beforeElement(level);
  sink_(nlohmann::json(std::string(name)).dump());
  sink_(indent_ < 0 ? ":" : ": ");
  afterKey_ = true;
}

void JsonStreamWriter::value(const nlohmann::json& v) {
  beforeValue();
  if (indent_ < 0) {
    sink_(v.dump());
    return;
  }
  // A value inside the document is indented by its depth: the same text with every line after
  // the first moved right (a dump has no raw newline inside a string).
  const std::string text = v.dump(indent_);
  const std::string margin(size_t(indent_) * levels_.size(), ' ');
  if (margin.empty()) {
    sink_(text);
    return;
  }
  size_t from = 0;
  for (size_t nl; (nl = text.find('\n', from)) != std::string::npos; from = nl + 1) {
    sink_(std::string_view(text).substr(from, nl + 1 - from));
    sink_(margin);
  }
  sink_(std::string_view(text).substr(from));
}

void JsonStreamWriter::members(const nlohmann::json& object) {
  for (const auto& [name, v] : object.items()) {
    key(name);
    value(v);
  }
}

void JsonStreamWriter::end() {
  if (levels_.empty() || afterKey_)
    throw std::logic_error("JsonStreamWriter: end() with nothing open, or after a key");
  const Level level = std::move(levels_.back());
  levels_.pop_back();
  if (level.count > 0 && indent_ >= 0) newLine(levels_.size());
  sink_(level.object ? "}" : "]");
}

void JsonStreamWriter::open(bool object) {
  beforeValue();
  sink_(object ? "{" : "[");
  levels_.push_back(Level{object, 0, {}});
}

void JsonStreamWriter::beforeValue() {
  if (afterKey_) {
    afterKey_ = false;
    return;
  }
  if (levels_.empty()) return;
  if (levels_.back().object)
    throw std::logic_error("JsonStreamWriter: a value in an object needs its key first");
  beforeElement(levels_.back());
}

void JsonStreamWriter::beforeElement(Level& level) {
  if (level.count++ > 0) sink_(",");
  if (indent_ >= 0) newLine(levels_.size());
}

void JsonStreamWriter::newLine(size_t depth) {
  sink_("\n");
  if (indent_ > 0) sink_(std::string(size_t(indent_) * depth, ' '));
}

}  // namespace uav::sim
