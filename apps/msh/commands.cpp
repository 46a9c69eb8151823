#include "msh/commands.hpp"

namespace msh::app {
std::vector<CommandSpec>& command_registry() {
  static std::vector<CommandSpec> registry;
  return registry;
}
}  // namespace msh::app
