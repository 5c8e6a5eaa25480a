#include "tsd/core/error.hpp"

#include <cmath>

namespace tsd {

Error::Error(ErrorKind kind, std::string subject, const std::string& message)
    : std::runtime_error(message), kind_(kind), subject_(std::move(subject)) {}

void require_positive(const char* name, double value) {
  if (!std::isfinite(value) || value <= 0) {
    throw Error(ErrorKind::kUsage, name, "must be a positive number, got " + std::to_string(value));
  }
}

std::string format_error_line(const std::string& program, const std::string& subject,
                              const std::string& message) {
  std::string line = program + ": ";
  if (!subject.empty()) line += subject + ": ";
  line += message;
  // One line, always: a multi-line message from a library is folded.
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return line;
}

}  // namespace tsd
