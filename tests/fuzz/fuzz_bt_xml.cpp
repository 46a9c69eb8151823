// libFuzzer target: the behavior-tree XML loader (BehaviorTree.CPP v4 dialect) with every
// mission node registered, on arbitrary text. Property: bad XML ends in bt::LoadError (a
// msh::config::InputError: a clear error with file:line) and nothing else.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "autonomy/blackboard.hpp"
#include "autonomy/bt/factory.hpp"
#include "autonomy/nodes/register_mission_nodes.hpp"
#include "config/input_error.hpp"

using namespace msh::autonomy;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static GlobalBlackboard blackboard;
  static nodes::MissionContext ctx = [] {
    nodes::MissionContext c;
    c.blackboard = &blackboard;
    return c;
  }();
  bt::Factory factory;
  nodes::register_mission_nodes(factory, &ctx);
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  try {
    (void)factory.create_tree_from_text(xml, blackboard.scope());
  } catch (const msh::config::InputError&) {
    // refused with a clear error
  }
  return 0;
}
