#include "config/input_error.hpp"

namespace msh::config {

InputError::InputError(const std::string& what) : std::runtime_error(what) {}

InputError::~InputError() = default;  // the vtable's home

}  // namespace msh::config
