#pragma once
/// Which planning method answers a plan: a handle to a row of the method registry
/// (method_registry.h). A new method is a registry row, not a new enumerator, so that adding one
/// touches its own folder and the registry alone (docs/planner.md, "Adding a method").
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace uav::planner {

struct MethodEntry;

class Method {
 public:
  /// The paper's method (the registry's first row): the default everywhere.
  constexpr Method() = default;
  /// The built-in methods that code names: the registry's first four rows, in this order
  /// (MethodRegistry.BuiltInsAreTheFirstRows checks it).
  static const Method Paper, Refined, Grid, RrtStar;

  /// The method of that registry name, or nullopt.
  static std::optional<Method> named(std::string_view name);
  /// Every method, in registry order.
  static std::vector<Method> all();

  const MethodEntry& entry() const;
  std::string_view name() const;
  friend constexpr bool operator==(Method a, Method b) { return a.row_ == b.row_; }

 private:
  constexpr explicit Method(uint8_t row) : row_(row) {}
  uint8_t row_ = 0;
};

inline constexpr Method Method::Paper{0};
inline constexpr Method Method::Refined{1};
inline constexpr Method Method::Grid{2};
inline constexpr Method Method::RrtStar{3};

/// The registry name ("paper", "refined", ...): in scenario files, on the command line, in
/// Python and in plans.json.
std::string_view toString(Method m);
/// The method of that name, or nullopt.
std::optional<Method> parseMethod(std::string_view name);
/// Every method name, in registry order.
const std::vector<std::string>& methodNames();
/// The names joined for a help text ("a, b, c or d") or a list option ("a,b,c,d").
std::string methodNameList(std::string_view separator = ", ", std::string_view last = " or ");

}  // namespace uav::planner
