#pragma once
/// The failures that are the user's to fix, exit status 2 on the command line (docs/errors.md):
/// input that cannot be used, with every problem found, and an output that cannot be written.
/// What a planner cannot do is no error: it is a status (planner::PlanStatus, sim::Outcome).
#include <stdexcept>
#include <string>
#include <vector>

namespace uav::io {

/// Input that cannot be used: a file, a value in it, an option or an argument. Every problem
/// found, one a line, each starting with its source: "FILE: JSON.PATH: what is wrong"
/// ("FILE:LINE:COLUMN: ..." for JSON syntax errors). what() joins them with newlines.
/// (Python raises it as uavsim.ScenarioError, the name its first users knew.)
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

/// An output that cannot be written (a folder that cannot be made, a file that cannot be
/// opened, written or put into place, a full disk). The message starts with the path.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace uav::io
