#pragma once
// The one exception type for bad external input (a file, a flag, a model). Broken invariants are
// assertions; expected outcomes (no route, stuck) are statuses in result structs.

#include <stdexcept>
#include <string>

namespace tsd {

/// What kind of bad input, which decides the exit code (CONTRACTS.md).
enum class ErrorKind {
  kUsage = 64,        ///< bad usage: a flag value out of range
  kInvalidData = 65,  ///< a map or model that is malformed
  kNoInput = 66,      ///< an input file that is missing or unreadable
  kInternal = 70,     ///< a bug: should never be seen
  kCantCreate = 73,   ///< an output that cannot be written
};

/// Bad external input. `what()` is the message without the program name; `subject()` is the
/// file or flag it concerns (may be empty).
class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, std::string subject, const std::string& message);

  ErrorKind kind() const { return kind_; }
  const std::string& subject() const { return subject_; }
  /// The exit code CONTRACTS.md assigns to this kind.
  int exit_code() const { return static_cast<int>(kind_); }

 private:
  ErrorKind kind_;
  std::string subject_;
};

/// Throws Error(kUsage) naming `name` unless `value` is finite and > 0 (config validation).
void require_positive(const char* name, double value);

/// Formats an error line: "program: subject: message" (subject omitted when empty).
std::string format_error_line(const std::string& program, const std::string& subject,
                              const std::string& message);

}  // namespace tsd
