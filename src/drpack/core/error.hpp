#pragma once
// drpack reports every refusal with one exception type that names what was wrong and why,
// so the CLI can print it and exit non-zero without writing any output.
#include <stdexcept>
#include <string>

namespace drpack {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad user input: a config key, a command-line value or a file field.
class InputError : public Error {
 public:
  InputError(const std::string& field, const std::string& reason)
      : Error(field + ": " + reason), field_(field), reason_(reason) {}
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string field_, reason_;
};

// A run that cannot go on: blow-up, instability, an unreachable target.
class SimulationError : public Error {
 public:
  using Error::Error;
};

// The user asked the run to stop (SIGINT, SIGTERM): the running stage wrote its checkpoint, so
// the same command resumes it.
class Interrupted : public Error {
 public:
  using Error::Error;
};

}  // namespace drpack
