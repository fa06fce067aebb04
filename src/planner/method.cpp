#include "planner/method.h"

#include "planner/method_registry.h"

namespace uav::planner {

std::optional<Method> Method::named(std::string_view name) {
  const std::span<const MethodEntry> rows = methodRegistry();
  for (size_t i = 0; i < rows.size(); ++i)
    if (rows[i].name == name) return Method(static_cast<uint8_t>(i));
  return std::nullopt;
}

std::vector<Method> Method::all() {
  std::vector<Method> out;
  for (size_t i = 0; i < methodRegistry().size(); ++i)
    out.push_back(Method(static_cast<uint8_t>(i)));
  return out;
}

const MethodEntry& Method::entry() const {
  return methodRegistry()[row_];
}

std::string_view Method::name() const {
  return entry().name;
}

std::string_view toString(Method m) {
  return m.name();
}

std::optional<Method> parseMethod(std::string_view name) {
  return Method::named(name);
}

const std::vector<std::string>& methodNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const MethodEntry& row : methodRegistry()) out.emplace_back(row.name);
    return out;
  }();
  return names;
}

std::string methodNameList(std::string_view separator, std::string_view last) {
  const std::vector<std::string>& names = methodNames();
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? last : separator;
    out += names[i];
  }
  return out;
}

std::optional<SettingsProblem> methodSettingsProblem(Method method, const PlannerParams& params,
                                                     const Rect& battlefield) {
  const MethodEntry& row = method.entry();
  return row.settingsProblem ? row.settingsProblem(params, battlefield) : std::nullopt;
}

}  // namespace uav::planner
