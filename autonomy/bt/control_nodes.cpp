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

// --- Sequence ----------------------------------------------------------------------------
NodeStatus SequenceNode::tick() {
  if (status() == NodeStatus::kIdle) all_skipped_ = true;
  set_status(NodeStatus::kRunning);
  while (current_ < child_count()) {
    const NodeStatus s = child(current_)->execute_tick();
    all_skipped_ = all_skipped_ && s == NodeStatus::kSkipped;
    switch (s) {
      case NodeStatus::kRunning:
        return s;
      case NodeStatus::kFailure:
        reset_children();
        current_ = 0;
        return s;
      case NodeStatus::kSuccess:
      case NodeStatus::kSkipped:
        ++current_;
        break;
      case NodeStatus::kIdle:
        break;
    }
  }
  reset_children();
  current_ = 0;
  return all_skipped_ ? NodeStatus::kSkipped : NodeStatus::kSuccess;
}

void SequenceNode::halt() {
  current_ = 0;
  ControlNode::halt();
}

// --- SequenceWithMemory --------------------------------------------------------------------
NodeStatus SequenceWithMemoryNode::tick() {
  if (status() == NodeStatus::kIdle) all_skipped_ = true;
  set_status(NodeStatus::kRunning);
  while (current_ < child_count()) {
    const NodeStatus s = child(current_)->execute_tick();
    all_skipped_ = all_skipped_ && s == NodeStatus::kSkipped;
    switch (s) {
      case NodeStatus::kRunning:
        return s;
      case NodeStatus::kFailure:
        // Keep current_: the next tick resumes at the failed child (BT.CPP v4).
        for (std::size_t i = current_; i < child_count(); ++i)
          halt_child(i);
        return s;
      case NodeStatus::kSuccess:
      case NodeStatus::kSkipped:
        ++current_;
        break;
      case NodeStatus::kIdle:
        break;
    }
  }
  reset_children();
  current_ = 0;
  return all_skipped_ ? NodeStatus::kSkipped : NodeStatus::kSuccess;
}

void SequenceWithMemoryNode::halt() {
  // As BT.CPP v4: the memory (current_) survives a halt.
  ControlNode::halt();
}

// --- ReactiveSequence ----------------------------------------------------------------------
NodeStatus ReactiveSequenceNode::tick() {
  bool all_skipped = true;
  set_status(NodeStatus::kRunning);
  for (std::size_t i = 0; i < child_count(); ++i) {
    const NodeStatus s = child(i)->execute_tick();
    all_skipped = all_skipped && s == NodeStatus::kSkipped;
    switch (s) {
      case NodeStatus::kRunning:
        // Earlier children restart from Idle next tick; a later running child is halted.
        for (std::size_t j = 0; j < child_count(); ++j) {
          if (j != i) halt_child(j);
        }
        return s;
      case NodeStatus::kFailure:
        reset_children();
        return s;
      case NodeStatus::kSkipped:
        halt_child(i);
        break;
      case NodeStatus::kSuccess:
      case NodeStatus::kIdle:
        break;
    }
  }
  reset_children();
  return all_skipped ? NodeStatus::kSkipped : NodeStatus::kSuccess;
}

// --- Fallback ------------------------------------------------------------------------------
NodeStatus FallbackNode::tick() {
  if (status() == NodeStatus::kIdle) all_skipped_ = true;
  set_status(NodeStatus::kRunning);
  while (current_ < child_count()) {
    const NodeStatus s = child(current_)->execute_tick();
    all_skipped_ = all_skipped_ && s == NodeStatus::kSkipped;
    switch (s) {
      case NodeStatus::kRunning:
        return s;
      case NodeStatus::kSuccess:
        reset_children();
        current_ = 0;
        return s;
      case NodeStatus::kFailure:
      case NodeStatus::kSkipped:
        ++current_;
        break;
      case NodeStatus::kIdle:
        break;
    }
  }
  reset_children();
  current_ = 0;
  return all_skipped_ ? NodeStatus::kSkipped : NodeStatus::kFailure;
}

void FallbackNode::halt() {
  current_ = 0;
  ControlNode::halt();
}

// --- ReactiveFallback ----------------------------------------------------------------------
NodeStatus ReactiveFallbackNode::tick() {
  bool all_skipped = true;
  set_status(NodeStatus::kRunning);
  for (std::size_t i = 0; i < child_count(); ++i) {
    const NodeStatus s = child(i)->execute_tick();
    all_skipped = all_skipped && s == NodeStatus::kSkipped;
    switch (s) {
      case NodeStatus::kRunning:
        for (std::size_t j = 0; j < child_count(); ++j) {
          if (j != i) halt_child(j);
        }
        return s;
      case NodeStatus::kSuccess:
        reset_children();
        return s;
      case NodeStatus::kSkipped:
        halt_child(i);
        break;
      case NodeStatus::kFailure:
      case NodeStatus::kIdle:
        break;
    }
  }
  reset_children();
  return all_skipped ? NodeStatus::kSkipped : NodeStatus::kFailure;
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
