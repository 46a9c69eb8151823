#include "autonomy/bt/leaf_nodes.hpp"

#include <utility>

namespace msh::autonomy::bt {

NodeStatus SyncActionNode::tick() {
  const NodeStatus s = on_tick();
  if (s == NodeStatus::kRunning || s == NodeStatus::kIdle) {
    fail("a synchronous action returned " + std::string(to_string(s)));
  }
  return s;
}

NodeStatus StatefulActionNode::tick() {
  switch (status()) {
    case NodeStatus::kIdle:
      return on_start();
    case NodeStatus::kRunning:
      return on_running();
    default:
      return status();
  }
}

void StatefulActionNode::halt() {
  if (status() == NodeStatus::kRunning) on_halted();
}

NodeStatus ConditionNode::tick() {
  const NodeStatus s = on_tick();
  if (s == NodeStatus::kRunning || s == NodeStatus::kIdle) {
    fail("a condition returned " + std::string(to_string(s)));
  }
  return s;
}

SimpleActionNode::SimpleActionNode(const std::string& name, const NodeConfig& config,
                                   SimpleTickFunctor f)
    : SyncActionNode(name, config), functor_(std::move(f)) {}

NodeStatus SimpleActionNode::on_tick() {
  return functor_(*this);
}

SimpleConditionNode::SimpleConditionNode(const std::string& name, const NodeConfig& config,
                                         SimpleTickFunctor f)
    : ConditionNode(name, config), functor_(std::move(f)) {}

NodeStatus SimpleConditionNode::on_tick() {
  return functor_(*this);
}

}  // namespace msh::autonomy::bt
