#pragma once
#include <string>

#include "autonomy/bt/tree.hpp"
#include "autonomy/fsm/state.hpp"

namespace msh::autonomy::fsm {

/// A state whose behaviour is a behavior tree (every shipped state): tick() ticks the root
/// once, halt() halts the running nodes, reset() halts and returns the tree to Idle.
class BtState : public State {
 public:
  /// Takes ownership of `tree`.
  BtState(std::string name, bt::Tree tree) : State(std::move(name)), tree_(std::move(tree)) {}
  StateStatus tick(TimeNs now) override;
  void halt() override { tree_.halt(); }
  void reset() override { tree_.halt(); }
  /// The tree (e.g. to add status observers or mark nodes skipped).
  [[nodiscard]] bt::Tree& tree() { return tree_; }

 private:
  bt::Tree tree_;
};

}  // namespace msh::autonomy::fsm
