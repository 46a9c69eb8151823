#include "msh/commands.hpp"

#include "scenarios/trial_record.hpp"

namespace msh::app {
std::vector<CommandSpec>& command_registry() {
  static std::vector<CommandSpec> registry;
  return registry;
}

int trial_exit_code(const scenarios::TrialRecord& r) {
  if (r.outcome == scenarios::Outcome::kError) return kExitRunFailed;
  if (scenarios::is_unsafe_or_invalid(r.outcome)) return kExitUnsafe;
  return kExitOk;
}
}  // namespace msh::app
