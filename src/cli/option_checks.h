#pragma once
// The checks of the program's options and arguments, where they enter: a number is finite,
// whole where it counts or numbers something, and within a range stated readably; a path is not
// empty. A value that breaks its rule is an OptionError, "--frame-every must be a whole number
// >= 1, got 0", exit status 2 (main.cpp). CLI11's own range checks are not used: they let NaN
// through and state an open end as 309 digits of DBL_MAX.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace uav::cli {

/// A bad option value; the message names the option and what it takes.
class OptionError : public CLI::ParseError {
 public:
  explicit OptionError(const std::string& message) : CLI::ParseError(message, 2) {}
};

/// What a number option takes: what the number is, whether it is whole, and its bounds.
struct NumberRule {
  std::string what = "a number";  ///< "a time in seconds", "a whole number", "a target number"
  bool whole = false;             ///< a count or a number of something: no fraction
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool loOpen = false;  ///< lo itself is refused
  std::string note;     ///< said after the range: "(the scenario has 3 targets)"

  /// A whole number in [lo, hi] (no upper bound by default).
  static NumberRule wholeFrom(int64_t lo, int64_t hi = std::numeric_limits<int64_t>::max(),
                              std::string what = "a whole number");
  /// A number in [lo, hi].
  static NumberRule from(double lo, double hi = std::numeric_limits<double>::infinity(),
                         std::string what = "a number");
  /// A number >= lo.
  static NumberRule atLeast(double lo, std::string what = "a number");
  /// A number > lo.
  static NumberRule above(double lo, std::string what = "a number");

  /// "a whole number >= 1", "a number from 0 to 1", "a time in seconds > 0", then the note.
  std::string describe() const;
};

/// The number `text` stands for, by `rule`; throws OptionError naming `option` otherwise:
/// "--k must be a number from 0 to 1, got nan". `typeMax` bounds what the option's variable
/// holds (INT_MAX for an int) when the rule itself has no upper bound.
double parseNumber(const std::string& option, const std::string& text, const NumberRule& rule,
                   double typeMax = std::numeric_limits<double>::infinity());

/// "--shard must be ..., got "4/4"": the message of an option whose text has a form of its own.
[[noreturn]] void refuseOption(const std::string& option, const std::string& expected,
                               const std::string& text);

/// Number options, checked by `rule` as they are parsed.
CLI::Option* addNumberOption(CLI::App& cmd, const std::string& name, double& value,
                             const NumberRule& rule, const std::string& help);
CLI::Option* addNumberOption(CLI::App& cmd, const std::string& name, std::optional<double>& value,
                             const NumberRule& rule, const std::string& help);
/// A whole-number option; `rule` must be whole.
CLI::Option* addNumberOption(CLI::App& cmd, const std::string& name, int& value,
                             const NumberRule& rule, const std::string& help);

/// A path option ("--out") or argument ("scenario"); given empty, it is an OptionError: "--out
/// must name a file, got an empty path" (an argument is named in capitals: SCENARIO). `what`
/// is "a file" or "a folder".
CLI::Option* addPathOption(CLI::App& cmd, const std::string& name, std::string& path,
                           const std::string& help, const std::string& what = "a file");
CLI::Option* addPathOption(CLI::App& cmd, const std::string& name, std::vector<std::string>& paths,
                           const std::string& help, const std::string& what = "a file");

}  // namespace uav::cli
