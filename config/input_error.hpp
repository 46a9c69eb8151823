#pragma once
// The one family of bad-input errors (DESIGN.md "Errors and bad input"): every reader of outside
// input -- YAML, XML, JSON, .plan, DEM metadata, CSV, flags -- throws a type derived from
// InputError, its message starting with `file:line:col:` where the input has places. The CLI
// maps the whole family to exit code 2, whatever the module that threw.
#include <stdexcept>
#include <string>

namespace msh::config {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what);
  InputError(const InputError&) = default;
  InputError& operator=(const InputError&) = default;
  InputError(InputError&&) = default;
  InputError& operator=(InputError&&) = default;
  ~InputError() override;
};

}  // namespace msh::config
