#pragma once
#include <stdexcept>
#include <string>
#include "config/input_error.hpp"

namespace msh::autonomy::bt {

/// The single error type of tree loading and building: what() is "file:line: message".
class LoadError : public msh::config::InputError {
 public:
  /// An error at `file`:`line` (line 0 when there is no line, e.g. a missing main tree).
  LoadError(std::string file, int line, std::string message);

  /// The XML file (or the virtual name given to a string) the error is in.
  [[nodiscard]] const std::string& file() const { return file_; }
  /// 1-based line number in file(); 0 when unknown.
  [[nodiscard]] int line() const { return line_; }
  /// The message without the "file:line: " prefix.
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_ = 0;
  std::string message_;
};

/// Error raised while ticking (a node broke its contract, e.g. a synchronous action returned
/// Running, or Timeout ticked without a clock). Never raised by a well-formed tree.
class RuntimeError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace msh::autonomy::bt
