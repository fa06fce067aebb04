#include "geo/record_fields.h"

#include <cmath>

#include "scenario/scenario.h"

namespace uav::geo {

using nlohmann::json;

namespace {

// A value as the message shows it: short, so that a long array does not fill the screen.
std::string shown(const json& v) {
  std::string text = v.dump();
  return text.size() > 40 ? text.substr(0, 37) + "..." : text;
}

}  // namespace

std::string RecordFields::join(const std::string& at, const std::string& key) {
  return at.empty() ? key : at + "." + key;
}

void RecordFields::fail(const std::string& path, const std::string& what) const {
  throw io::InputError({file_ + ": " + path + ": " + what});
}

const json& RecordFields::need(const json& obj, const std::string& key,
                               const std::string& at) const {
  if (!obj.contains(key)) fail(join(at, key), "missing (a file of uavsim run has it)");
  return obj[key];
}

const json& RecordFields::object(const json& obj, const std::string& key,
                                 const std::string& at) const {
  const json& v = need(obj, key, at);
  if (!v.is_object()) fail(join(at, key), "expected an object, got " + shown(v));
  return v;
}

const json& RecordFields::array(const json& obj, const std::string& key,
                                const std::string& at) const {
  const json& v = need(obj, key, at);
  if (!v.is_array()) fail(join(at, key), "expected an array, got " + shown(v));
  return v;
}

const std::string& RecordFields::string(const json& obj, const std::string& key,
                                        const std::string& at) const {
  const json& v = need(obj, key, at);
  if (!v.is_string()) fail(join(at, key), "expected a string, got " + shown(v));
  return v.get_ref<const std::string&>();
}

double RecordFields::number(const json& obj, const std::string& key, const std::string& at) const {
  const json& v = need(obj, key, at);
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    fail(join(at, key), "expected a finite number, got " + shown(v));
  return v.get<double>();
}

bool RecordFields::boolean(const json& obj, const std::string& key, const std::string& at) const {
  const json& v = need(obj, key, at);
  if (!v.is_boolean()) fail(join(at, key), "expected true or false, got " + shown(v));
  return v.get<bool>();
}

size_t RecordFields::count(const json& obj, const std::string& key, const std::string& at) const {
  const json& v = need(obj, key, at);
  if (!v.is_number_unsigned()) fail(join(at, key), "expected a whole number >= 0, got " + shown(v));
  return v.get<size_t>();
}

void RecordFields::integer(const json& obj, const std::string& key, const std::string& at) const {
  const json& v = need(obj, key, at);
  if (!v.is_number_integer()) fail(join(at, key), "expected a whole number, got " + shown(v));
}

void RecordFields::point(const json& v, const std::string& path) const {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() ||
      !std::isfinite(v[0].get<double>()) || !std::isfinite(v[1].get<double>()))
    fail(path, "expected [x, y] in km, two finite numbers, got " + shown(v));
}

const json& RecordFields::objectAt(const json& array, size_t i, const std::string& at) const {
  const json& v = array[i];
  if (!v.is_object())
    fail(at + "[" + std::to_string(i) + "]", "expected an object, got " + shown(v));
  return v;
}

}  // namespace uav::geo
