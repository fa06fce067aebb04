#include "cli/option_checks.h"

#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>

#include "io/json/json_reader.h"

namespace uav::cli {

namespace {

constexpr size_t kMaxShownText = 40;

/// What was given, for messages: the number as typed, anything else in quotes.
std::string shown(const std::string& text, bool isNumber) {
  if (text.empty()) return "an empty value";
  const std::string cut =
      text.size() > kMaxShownText ? text.substr(0, kMaxShownText) + "..." : text;
  return isNumber ? cut : "\"" + cut + "\"";
}

/// "--out" stays; an argument "scenario" is named SCENARIO, as the usage lines name it.
std::string displayName(const std::string& name) {
  if (name.rfind('-', 0) == 0) return name;
  std::string upper = name;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return upper;
}

CLI::Validator nonEmptyPath(const std::string& name, const std::string& what) {
  const std::string message = displayName(name) + " must name " + what + ", got an empty path";
  // Thrown rather than returned: CLI11 would put the option's name and a colon before it.
  return CLI::Validator(
      [message](std::string& path) -> std::string {
        if (path.empty()) throw OptionError(message);
        return {};
      },
      "");
}

}  // namespace

NumberRule NumberRule::wholeFrom(int64_t lo, int64_t hi, std::string what) {
  NumberRule r;
  r.what = std::move(what);
  r.whole = true;
  r.lo = double(lo);
  r.hi = hi == std::numeric_limits<int64_t>::max() ? std::numeric_limits<double>::infinity()
                                                   : double(hi);
  return r;
}

NumberRule NumberRule::from(double lo, double hi, std::string what) {
  NumberRule r;
  r.what = std::move(what);
  r.lo = lo;
  r.hi = hi;
  return r;
}

NumberRule NumberRule::atLeast(double lo, std::string what) {
  return from(lo, std::numeric_limits<double>::infinity(), std::move(what));
}

NumberRule NumberRule::above(double lo, std::string what) {
  NumberRule r = atLeast(lo, std::move(what));
  r.loOpen = true;
  return r;
}

std::string NumberRule::describe() const {
  using io::json::formatNumber;
  const bool hasLo = std::isfinite(lo), hasHi = std::isfinite(hi);
  std::string text = what;
  if (hasLo && hasHi)  // closed: above() has no upper bound
    text += " from " + formatNumber(lo) + " to " + formatNumber(hi);
  else if (hasLo)
    text += (loOpen ? " > " : " >= ") + formatNumber(lo);
  else if (hasHi)
    text += " <= " + formatNumber(hi);
  if (!note.empty()) text += " " + note;
  return text;
}

void refuseOption(const std::string& option, const std::string& expected, const std::string& text) {
  throw OptionError(option + " must be " + expected + ", got " + shown(text, false));
}

double parseNumber(const std::string& option, const std::string& text, const NumberRule& rule,
                   double typeMax) {
  // A leading '+' is allowed as people write it; from_chars takes neither it nor spaces.
  const char* begin = text.c_str() + (text.rfind('+', 0) == 0 ? 1 : 0);
  const char* end = text.c_str() + text.size();
  double x = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, x);
  const bool readAll = begin != end && ptr == end;
  auto refuse = [&](bool isNumber, const std::string& after = "") {
    throw OptionError(option + " must be " + rule.describe() + ", got " + shown(text, isNumber) +
                      after);
  };
  if (!readAll || (ec != std::errc() && ec != std::errc::result_out_of_range)) refuse(false);
  // Out of range for a double ("1e999") is not finite either.
  if (ec == std::errc::result_out_of_range || !std::isfinite(x)) refuse(true);
  if (rule.whole && std::floor(x) != x) refuse(true);
  const bool aboveLo = rule.loOpen ? x > rule.lo : x >= rule.lo;
  if (!aboveLo || x > rule.hi) refuse(true);
  if (x > typeMax) refuse(true, " (at most " + io::json::formatNumber(typeMax) + ")");
  return x;
}

CLI::Option* addNumberOption(CLI::App& cmd, const std::string& name, double& value,
                             const NumberRule& rule, const std::string& help) {
  return cmd
      .add_option_function<std::string>(
          name,
          [&value, name, rule](const std::string& text) { value = parseNumber(name, text, rule); },
          help)
      ->type_name("NUMBER");
}

CLI::Option* addNumberOption(CLI::App& cmd, const std::string& name, std::optional<double>& value,
                             const NumberRule& rule, const std::string& help) {
  return cmd
      .add_option_function<std::string>(
          name,
          [&value, name, rule](const std::string& text) { value = parseNumber(name, text, rule); },
          help)
      ->type_name("NUMBER");
}

CLI::Option* addNumberOption(CLI::App& cmd, const std::string& name, int& value,
                             const NumberRule& rule, const std::string& help) {
  NumberRule whole = rule;
  whole.whole = true;
  return cmd
      .add_option_function<std::string>(
          name,
          [&value, name, whole](const std::string& text) {
            value = static_cast<int>(parseNumber(name, text, whole, double(INT_MAX)));
          },
          help)
      ->type_name("INT");
}

CLI::Option* addPathOption(CLI::App& cmd, const std::string& name, std::string& path,
                           const std::string& help, const std::string& what) {
  return cmd.add_option(name, path, help)->check(nonEmptyPath(name, what));
}

CLI::Option* addPathOption(CLI::App& cmd, const std::string& name, std::vector<std::string>& paths,
                           const std::string& help, const std::string& what) {
  return cmd.add_option(name, paths, help)->check(nonEmptyPath(name, what));
}

}  // namespace uav::cli
