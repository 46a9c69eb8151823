#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "autonomy/bt/tree_node.hpp"

namespace msh::autonomy::bt {

/// Base of control nodes (one or more children). halt() halts running children.
class ControlNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  [[nodiscard]] NodeCategory category() const override { return NodeCategory::kControl; }
  [[nodiscard]] std::span<TreeNode* const> children() const override { return children_; }
  /// Appends a child (the factory does this while building).
  virtual void add_child(TreeNode* child) { children_.push_back(child); }

 protected:
  void halt() override;
  /// Halts child i if running, and resets it to Idle.
  void halt_child(std::size_t i);
  /// halt_child for every child.
  void reset_children();
  /// Number of children.
  [[nodiscard]] std::size_t child_count() const { return children_.size(); }
  /// Child i.
  [[nodiscard]] TreeNode* child(std::size_t i) const { return children_[i]; }
  /// Sequence (`stop_on` Failure) / Fallback (`stop_on` Success) loop from *current; with
  /// `memory` a stop keeps *current (SequenceWithMemory).
  NodeStatus tick_in_order(std::size_t* current, bool* all_skipped, NodeStatus stop_on,
                           bool memory);
  /// ReactiveSequence (`stop_on` Failure) / ReactiveFallback (`stop_on` Success) tick.
  NodeStatus tick_reactive(NodeStatus stop_on);

 private:
  std::vector<TreeNode*> children_;
};

/// The Sequence / Fallback family: ticks children in order and stops at the first that returns
/// `StopOn` (tick_in_order). Without `Memory` a halt restarts it from the first child.
template <NodeStatus StopOn, bool Memory>
class InOrderNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;

 private:
  NodeStatus tick() override { return tick_in_order(&current_, &all_skipped_, StopOn, Memory); }
  void halt() override {
    if constexpr (!Memory) current_ = 0;
    ControlNode::halt();
  }
  std::size_t current_ = 0;
  bool all_skipped_ = true;
};

/// The reactive family: every tick from the first child, stopping at `StopOn` (tick_reactive).
template <NodeStatus StopOn>
class ReactiveNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;

 private:
  NodeStatus tick() override { return tick_reactive(StopOn); }
};

/// <Sequence>: ticks children in order; Failure of one fails it (and restarts from the first
/// next time); Running returns Running and resumes that child next tick. Skipped children are
/// passed over; all skipped -> Skipped.
using SequenceNode = InOrderNode<NodeStatus::kFailure, false>;

/// <SequenceWithMemory>: as Sequence, but after a Failure it resumes from the failed child
/// (the memory is kept across halts too, as BT.CPP v4).
using SequenceWithMemoryNode = InOrderNode<NodeStatus::kFailure, true>;

/// <ReactiveSequence>: every tick re-ticks all children from the first; when one returns
/// Running the others are halted/reset; an earlier Failure halts the running later child.
using ReactiveSequenceNode = ReactiveNode<NodeStatus::kFailure>;

/// <Fallback>: ticks children in order until one succeeds; all fail -> Failure.
using FallbackNode = InOrderNode<NodeStatus::kSuccess, false>;

/// <ReactiveFallback>: every tick from the first child; an earlier Success halts the running
/// later child.
using ReactiveFallbackNode = ReactiveNode<NodeStatus::kSuccess>;

/// <IfThenElse>: 2 or 3 children. If the first succeeds tick the second, else the third (or
/// fail when there is none); the branch taken runs to completion.
class IfThenElseNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;

 private:
  NodeStatus tick() override;
  void halt() override;
  std::size_t branch_ = 0;
};

/// <WhileDoElse>: 2 or 3 children. The condition (first) is re-ticked every tick; on Success the
/// second runs (the third is halted), on Failure the third (or Failure) and the second is halted.
class WhileDoElseNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;

 private:
  NodeStatus tick() override;
};

/// <Parallel success_count="-1" failure_count="1">: ticks all unfinished children each tick;
/// Success when success_count children succeeded, Failure when failure_count failed or success
/// became impossible. Negative thresholds count from the number of children (-1 = all).
class ParallelNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;
  /// Ports: success_count (int, -1), failure_count (int, 1).
  static PortsList provided_ports();
  void add_child(TreeNode* child) override;

 private:
  NodeStatus tick() override;
  void halt() override;
  void clear();
  [[nodiscard]] std::size_t threshold(int t) const;
  std::vector<std::uint8_t> completed_;
  std::size_t success_ = 0;
  std::size_t failure_ = 0;
};

}  // namespace msh::autonomy::bt
