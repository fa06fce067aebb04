#pragma once
/// Checks of the JSON files of a run folder (summary.json, plans.json) before export reads them:
/// each field export uses is there with its type, every number finite. Internal to run_record.
#include <nlohmann/json.hpp>
#include <string>

namespace uav::geo {

/// The fields of one JSON file. Each check throws io::InputError "FILE: PATH: what is
/// wrong" (PATH as `targets[2].hit_position_km`) on the first field that is not as expected.
class RecordFields {
 public:
  explicit RecordFields(std::string file) : file_(std::move(file)) {}

  /// obj[key], which must be there. `at` is obj's own path ("" for the document).
  const nlohmann::json& need(const nlohmann::json& obj, const std::string& key,
                             const std::string& at) const;
  const nlohmann::json& object(const nlohmann::json& obj, const std::string& key,
                               const std::string& at) const;
  const nlohmann::json& array(const nlohmann::json& obj, const std::string& key,
                              const std::string& at) const;
  const std::string& string(const nlohmann::json& obj, const std::string& key,
                            const std::string& at) const;
  double number(const nlohmann::json& obj, const std::string& key, const std::string& at) const;
  bool boolean(const nlohmann::json& obj, const std::string& key, const std::string& at) const;
  /// A whole number >= 0.
  size_t count(const nlohmann::json& obj, const std::string& key, const std::string& at) const;
  /// A whole number (a plan's id).
  void integer(const nlohmann::json& obj, const std::string& key, const std::string& at) const;
  /// [x, y] in km, both finite.
  void point(const nlohmann::json& value, const std::string& path) const;
  /// The element `i` of array `at`, which must be an object.
  const nlohmann::json& objectAt(const nlohmann::json& array, size_t i,
                                 const std::string& at) const;

  /// Throws "FILE: PATH: what".
  [[noreturn]] void fail(const std::string& path, const std::string& what) const;

  /// at + "." + key, or key at the top.
  static std::string join(const std::string& at, const std::string& key);

 private:
  std::string file_;
};

}  // namespace uav::geo
