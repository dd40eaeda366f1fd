#pragma once
// Error types of the project: InputError for bad user input (a message naming the file, line or
// field and the reason), LDT_CHECK for internal invariants that must hold in every build.
#include <sstream>
#include <stdexcept>
#include <string>

namespace ldt {

/// Bad user input (scenario, URDF, dataset, results file, command-line value). The message names
/// the thing that is wrong and why; main() prints it and exits non-zero.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// A broken internal invariant (a bug, not bad input).
class InternalError : public std::logic_error {
 public:
  explicit InternalError(const std::string& message) : std::logic_error(message) {}
};

}  // namespace ldt

/// Always-on invariant check (also in Release): throws ldt::InternalError with file:line.
#define LDT_CHECK(cond, msg)                                                                \
  do {                                                                                      \
    if (!(cond)) {                                                                          \
      std::ostringstream ldt_check_os_;                                                     \
      ldt_check_os_ << __FILE__ << ":" << __LINE__ << ": check failed: " #cond ": " << msg; \
      throw ::ldt::InternalError(ldt_check_os_.str());                                      \
    }                                                                                       \
  } while (0)
