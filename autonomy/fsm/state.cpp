#include "autonomy/fsm/state.hpp"

#include <algorithm>
#include <stdexcept>

namespace msh::autonomy::fsm {

const char* to_string(StateStatus status) {
  switch (status) {
    case StateStatus::kIdle:
      return "Idle";
    case StateStatus::kRunning:
      return "Running";
    case StateStatus::kSuccess:
      return "Success";
    case StateStatus::kFailure:
      return "Failure";
  }
  return "?";
}

void ScriptedState::on_enter(TimeNs /*now*/) {
  ticks_ = 0;
  ++entries_;
}

StateStatus ScriptedState::tick(TimeNs /*now*/) {
  const auto i = static_cast<size_t>(ticks_++);
  if (script_.empty()) return StateStatus::kRunning;
  return script_[std::min(i, script_.size() - 1)];
}

void StateRegistry::add(const std::string& type, Factory factory) {
  factories_[type] = std::move(factory);
}

std::unique_ptr<State> StateRegistry::make(const StateSpec& spec) const {
  const std::string& type = spec.type.empty() ? spec.name : spec.type;
  auto it = factories_.find(type);
  if (it != factories_.end()) return it->second(spec);
  if (default_) return default_(spec);
  throw std::runtime_error(spec.where.str() + ": no State class registered for '" + type + "'");
}

}  // namespace msh::autonomy::fsm
