#include "autonomy/blackboard.hpp"

namespace msh::autonomy {

GlobalBlackboard::GlobalBlackboard() : scope_(bt::Blackboard::create()) {}

bool GlobalBlackboard::has(std::string_view key) const {
  const bt::BlackboardEntry* e = scope_->find_entry(key);
  return e != nullptr && e->has_value;
}

}  // namespace msh::autonomy
