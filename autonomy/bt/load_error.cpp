#include "autonomy/bt/load_error.hpp"

#include <utility>

namespace msh::autonomy::bt {

LoadError::LoadError(std::string file, int line, std::string message)
    : msh::config::InputError(file + ":" + std::to_string(line) + ": " + message),
      file_(std::move(file)),
      line_(line),
      message_(std::move(message)) {}

}  // namespace msh::autonomy::bt
