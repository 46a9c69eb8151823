#include "autonomy/bt/control_nodes.hpp"

#include <algorithm>

// Semantics follow BehaviorTree.CPP v4 (src/controls/*.cpp), without the asynchronous
// wake-up variants.

namespace msh::autonomy::bt {

void ControlNode::halt() {
  reset_children();
}

void ControlNode::halt_child(std::size_t i) {
  children_[i]->halt_node();
}

void ControlNode::reset_children() {
  for (TreeNode* c : children_)
    c->halt_node();
}

// --- Sequence / Fallback family --------------------------------------------------------------
NodeStatus ControlNode::tick_in_order(std::size_t* current, bool* all_skipped, NodeStatus stop_on,
                                      bool memory) {
  const NodeStatus pass_on =
      stop_on == NodeStatus::kFailure ? NodeStatus::kSuccess : NodeStatus::kFailure;
  if (status() == NodeStatus::kIdle) *all_skipped = true;
  set_status(NodeStatus::kRunning);
  while (*current < child_count()) {
    const NodeStatus s = child(*current)->execute_tick();
    *all_skipped = *all_skipped && s == NodeStatus::kSkipped;
    if (s == NodeStatus::kRunning) return s;
    if (s == stop_on) {
      if (memory) {
        // Keep *current: the next tick resumes at the stopping child (BT.CPP v4).
        for (std::size_t i = *current; i < child_count(); ++i)
          halt_child(i);
      } else {
        reset_children();
        *current = 0;
      }
      return s;
    }
    ++*current;  // pass_on or Skipped: next child
  }
  reset_children();
  *current = 0;
  return *all_skipped ? NodeStatus::kSkipped : pass_on;
}

NodeStatus ControlNode::tick_reactive(NodeStatus stop_on) {
  const NodeStatus pass_on =
      stop_on == NodeStatus::kFailure ? NodeStatus::kSuccess : NodeStatus::kFailure;
  bool all_skipped = true;
  set_status(NodeStatus::kRunning);
  for (std::size_t i = 0; i < child_count(); ++i) {
    const NodeStatus s = child(i)->execute_tick();
    all_skipped = all_skipped && s == NodeStatus::kSkipped;
    if (s == NodeStatus::kRunning) {
      // Earlier children restart from Idle next tick; a later running child is halted.
      for (std::size_t j = 0; j < child_count(); ++j) {
        if (j != i) halt_child(j);
      }
      return s;
    }
    if (s == stop_on) {
      reset_children();
      return s;
    }
    if (s == NodeStatus::kSkipped) halt_child(i);  // so that it can be skipped again
  }
  reset_children();
  return all_skipped ? NodeStatus::kSkipped : pass_on;
}

// --- IfThenElse / WhileDoElse -----------------------------------------------------------------
NodeStatus IfThenElseNode::tick() {
  set_status(NodeStatus::kRunning);
  if (branch_ == 0) {
    const NodeStatus c = child(0)->execute_tick();
    if (c == NodeStatus::kRunning) return c;
    if (c == NodeStatus::kSuccess) {
      branch_ = 1;
    } else if (c == NodeStatus::kFailure && child_count() == 3) {
      branch_ = 2;
    } else {
      reset_children();
      return c;  // Failure without an else branch, or Skipped
    }
  }
  const NodeStatus s = child(branch_)->execute_tick();
  if (s == NodeStatus::kRunning) return s;
  reset_children();
  branch_ = 0;
  return s;
}

void IfThenElseNode::halt() {
  branch_ = 0;
  ControlNode::halt();
}

NodeStatus WhileDoElseNode::tick() {
  set_status(NodeStatus::kRunning);
  const NodeStatus c = child(0)->execute_tick();
  if (c == NodeStatus::kRunning) return c;
  NodeStatus s = c;
  if (c == NodeStatus::kSuccess) {
    if (child_count() == 3) halt_child(2);
    s = child(1)->execute_tick();
  } else if (c == NodeStatus::kFailure && child_count() == 3) {
    halt_child(1);
    s = child(2)->execute_tick();
  }
  if (s == NodeStatus::kRunning) return s;
  reset_children();
  return s;
}

// --- Parallel ------------------------------------------------------------------------------
PortsList ParallelNode::provided_ports() {
  return {input_port<int>("success_count", -1,
                          "children that must succeed (negative: children + 1 + value)"),
          input_port<int>("failure_count", 1,
                          "children that must fail (negative: children + 1 + value)")};
}

void ParallelNode::add_child(TreeNode* child) {
  ControlNode::add_child(child);
  completed_.push_back(0);
}

std::size_t ParallelNode::threshold(int t) const {
  if (t >= 0) return static_cast<std::size_t>(t);
  const auto n = static_cast<long>(child_count()) + t + 1;
  return n < 0 ? 0U : static_cast<std::size_t>(n);
}

void ParallelNode::clear() {
  std::fill(completed_.begin(), completed_.end(), std::uint8_t{0});
  success_ = 0;
  failure_ = 0;
}

NodeStatus ParallelNode::tick() {
  int success_port = -1;
  int failure_port = 1;
  get_input("success_count", &success_port);
  get_input("failure_count", &failure_port);
  const std::size_t n = child_count();
  const std::size_t need_success = threshold(success_port);
  const std::size_t need_failure = threshold(failure_port);
  if (n < need_success) fail("success_count exceeds the number of children");
  if (n < need_failure) fail("failure_count exceeds the number of children");
  set_status(NodeStatus::kRunning);
  std::size_t skipped = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (completed_[i] == 0) {
      switch (child(i)->execute_tick()) {
        case NodeStatus::kSkipped:
          ++skipped;
          break;
        case NodeStatus::kSuccess:
          completed_[i] = 1;
          ++success_;
          break;
        case NodeStatus::kFailure:
          completed_[i] = 1;
          ++failure_;
          break;
        case NodeStatus::kRunning:
        case NodeStatus::kIdle:
          break;
      }
    }
    if (success_ >= need_success || (success_port < 0 && success_ + skipped >= need_success)) {
      clear();
      reset_children();
      return NodeStatus::kSuccess;
    }
    if (n - failure_ < need_success || failure_ == need_failure) {
      clear();
      reset_children();
      return NodeStatus::kFailure;
    }
  }
  return skipped == n ? NodeStatus::kSkipped : NodeStatus::kRunning;
}

void ParallelNode::halt() {
  clear();
  ControlNode::halt();
}

}  // namespace msh::autonomy::bt
