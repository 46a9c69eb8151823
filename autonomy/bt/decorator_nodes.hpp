#pragma once
#include <array>
#include <span>
#include <string>

#include "autonomy/bt/tree_node.hpp"

namespace msh::autonomy::bt {

/// Base of decorators (exactly one child). halt() halts the child.
class DecoratorNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  [[nodiscard]] NodeCategory category() const override { return NodeCategory::kDecorator; }
  [[nodiscard]] std::span<TreeNode* const> children() const override {
    return child_[0] ? std::span<TreeNode* const>(child_) : std::span<TreeNode* const>();
  }
  /// Sets the child (the factory does this while building).
  void set_child(TreeNode* child) { child_[0] = child; }

 protected:
  void halt() override;
  /// Halts the child if running and resets it to Idle.
  void reset_child();
  /// The child.
  [[nodiscard]] TreeNode* child() const { return child_[0]; }
  /// Repeat (`again_on` Success) / RetryUntilSuccessful (`again_on` Failure): re-runs the child
  /// while it returns `again_on`, up to `limit` times (-1: forever, yielding Running between
  /// runs); *count is the runs so far.
  NodeStatus tick_looping(int limit, int* count, bool* all_skipped, NodeStatus again_on);
  /// Ticks the child; when it finishes or skips, resets it and clears *started.
  NodeStatus tick_child_once(bool* started);

 private:
  std::array<TreeNode*, 1> child_{nullptr};
};

/// <Inverter>: Success <-> Failure; Running / Skipped pass through.
class InverterNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 private:
  NodeStatus tick() override;
};

/// <ForceSuccess>: a finished child gives Success.
class ForceSuccessNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 private:
  NodeStatus tick() override;
};

/// <ForceFailure>: a finished child gives Failure.
class ForceFailureNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 private:
  NodeStatus tick() override;
};

/// <RetryUntilSuccessful num_attempts="N">: re-runs a failing child up to N times (-1: forever;
/// then it returns Running after each failed attempt instead of looping inside one tick).
class RetryUntilSuccessfulNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  /// Ports: num_attempts (int, required).
  static PortsList provided_ports();

 private:
  NodeStatus tick() override;
  void halt() override;
  int tries_ = 0;
  bool all_skipped_ = true;
};

/// <Repeat num_cycles="N">: re-runs a succeeding child N times (-1: forever; then it returns
/// Running after each cycle instead of looping inside one tick). Child Failure -> Failure.
class RepeatNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  /// Ports: num_cycles (int, required).
  static PortsList provided_ports();

 private:
  NodeStatus tick() override;
  void halt() override;
  int repeats_ = 0;
  bool all_skipped_ = true;
};

/// <Timeout msec="T">: halts the child and fails when it is still running T ms (tree clock)
/// after the decorator started. msec="0" disables the timeout (as BT.CPP).
class TimeoutNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  /// Ports: msec (unsigned, required).
  static PortsList provided_ports();

 private:
  NodeStatus tick() override;
  void halt() override;
  bool started_ = false;
  TimeNs deadline_ = 0;
  bool enabled_ = false;
};

/// <Delay delay_msec="T">: Running for T ms (tree clock), then ticks the child.
class DelayNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  /// Ports: delay_msec (unsigned, required).
  static PortsList provided_ports();

 private:
  NodeStatus tick() override;
  void halt() override;
  bool started_ = false;
  TimeNs until_ = 0;
};

/// <RunOnce then_skip="true">: runs the child to completion once; afterwards returns Skipped
/// (then_skip) or the first result again.
class RunOnceNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  /// Ports: then_skip (bool, true).
  static PortsList provided_ports();

 private:
  NodeStatus tick() override;
  bool done_ = false;
  NodeStatus result_ = NodeStatus::kIdle;
};

/// <KeepRunningUntilFailure>: Running while the child succeeds; Failure when it fails.
class KeepRunningUntilFailureNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 private:
  NodeStatus tick() override;
};

/// <SubTree ID="X">: the root of subtree X's instance, with its own blackboard scope.
class SubTreeNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  [[nodiscard]] NodeCategory category() const override { return NodeCategory::kSubTree; }
  /// The BehaviorTree ID this node instantiates.
  [[nodiscard]] const std::string& subtree_id() const { return subtree_id_; }
  /// Set by the factory.
  void set_subtree_id(std::string id) { subtree_id_ = std::move(id); }

 private:
  NodeStatus tick() override;
  std::string subtree_id_;
};

}  // namespace msh::autonomy::bt
