#include "autonomy/bt/decorator_nodes.hpp"

// Semantics follow BehaviorTree.CPP v4 (src/decorators/*.cpp). Timeout and Delay read the
// tree's clock instead of a timer thread.

namespace msh::autonomy::bt {

namespace {
constexpr TimeNs kNsPerMs = 1'000'000;
}

void DecoratorNode::halt() {
  reset_child();
}

void DecoratorNode::reset_child() {
  if (child_[0] != nullptr) child_[0]->halt_node();
}

// --- Inverter / ForceSuccess / ForceFailure -------------------------------------------------
NodeStatus InverterNode::tick() {
  set_status(NodeStatus::kRunning);
  const NodeStatus s = child()->execute_tick();
  switch (s) {
    case NodeStatus::kSuccess:
      reset_child();
      return NodeStatus::kFailure;
    case NodeStatus::kFailure:
      reset_child();
      return NodeStatus::kSuccess;
    default:
      return s;
  }
}

NodeStatus ForceSuccessNode::tick() {
  set_status(NodeStatus::kRunning);
  const NodeStatus s = child()->execute_tick();
  if (is_completed(s)) {
    reset_child();
    return NodeStatus::kSuccess;
  }
  return s;
}

NodeStatus ForceFailureNode::tick() {
  set_status(NodeStatus::kRunning);
  const NodeStatus s = child()->execute_tick();
  if (is_completed(s)) {
    reset_child();
    return NodeStatus::kFailure;
  }
  return s;
}

// --- RetryUntilSuccessful -------------------------------------------------------------------
PortsList RetryUntilSuccessfulNode::provided_ports() {
  return {input_port<int>("num_attempts", "attempts before failing (-1: forever)")};
}

NodeStatus RetryUntilSuccessfulNode::tick() {
  int max_attempts = 0;
  if (!get_input("num_attempts", &max_attempts)) fail("num_attempts is not set");
  bool loop = tries_ < max_attempts || max_attempts == -1;
  if (status() == NodeStatus::kIdle) all_skipped_ = true;
  set_status(NodeStatus::kRunning);
  while (loop) {
    const NodeStatus s = child()->execute_tick();
    all_skipped_ = all_skipped_ && s == NodeStatus::kSkipped;
    switch (s) {
      case NodeStatus::kSuccess:
        tries_ = 0;
        reset_child();
        return s;
      case NodeStatus::kFailure:
        ++tries_;
        loop = tries_ < max_attempts || max_attempts == -1;
        reset_child();
        // Unbounded: yield between attempts so one tick can never loop forever.
        if (max_attempts == -1) return NodeStatus::kRunning;
        break;
      case NodeStatus::kRunning:
        return s;
      case NodeStatus::kSkipped:
        reset_child();
        return s;
      case NodeStatus::kIdle:
        break;
    }
  }
  tries_ = 0;
  return all_skipped_ ? NodeStatus::kSkipped : NodeStatus::kFailure;
}

void RetryUntilSuccessfulNode::halt() {
  tries_ = 0;
  DecoratorNode::halt();
}

// --- Repeat ---------------------------------------------------------------------------------
PortsList RepeatNode::provided_ports() {
  return {input_port<int>("num_cycles", "repetitions (-1: forever)")};
}

NodeStatus RepeatNode::tick() {
  int cycles = 0;
  if (!get_input("num_cycles", &cycles)) fail("num_cycles is not set");
  bool loop = repeats_ < cycles || cycles == -1;
  if (status() == NodeStatus::kIdle) all_skipped_ = true;
  set_status(NodeStatus::kRunning);
  while (loop) {
    const NodeStatus s = child()->execute_tick();
    all_skipped_ = all_skipped_ && s == NodeStatus::kSkipped;
    switch (s) {
      case NodeStatus::kSuccess:
        ++repeats_;
        loop = repeats_ < cycles || cycles == -1;
        reset_child();
        if (cycles == -1) return NodeStatus::kRunning;
        break;
      case NodeStatus::kFailure:
        repeats_ = 0;
        reset_child();
        return s;
      case NodeStatus::kRunning:
        return s;
      case NodeStatus::kSkipped:
        reset_child();
        return s;
      case NodeStatus::kIdle:
        break;
    }
  }
  repeats_ = 0;
  return all_skipped_ ? NodeStatus::kSkipped : NodeStatus::kSuccess;
}

void RepeatNode::halt() {
  repeats_ = 0;
  DecoratorNode::halt();
}

// --- Timeout --------------------------------------------------------------------------------
PortsList TimeoutNode::provided_ports() {
  return {input_port<unsigned>("msec", "timeout [ms] on the tree clock (0: none)")};
}

NodeStatus TimeoutNode::tick() {
  if (!started_) {
    unsigned msec = 0;
    if (!get_input("msec", &msec)) fail("msec is not set");
    if (config().context == nullptr || !config().context->clock) {
      fail("Timeout needs a clock: Tree::set_clock or Factory::set_clock");
    }
    started_ = true;
    enabled_ = msec > 0;
    deadline_ = now() + static_cast<TimeNs>(msec) * kNsPerMs;
    set_status(NodeStatus::kRunning);
  } else if (enabled_ && now() >= deadline_) {
    // The timer expired while the child was running: halt it and fail (BT.CPP's timer
    // callback halts the child; the next tick returns Failure).
    started_ = false;
    reset_child();
    return NodeStatus::kFailure;
  }
  const NodeStatus s = child()->execute_tick();
  if (is_completed(s) || s == NodeStatus::kSkipped) {
    started_ = false;
    reset_child();
  }
  return s;
}

void TimeoutNode::halt() {
  started_ = false;
  DecoratorNode::halt();
}

// --- Delay ----------------------------------------------------------------------------------
PortsList DelayNode::provided_ports() {
  return {input_port<unsigned>("delay_msec", "delay [ms] on the tree clock before the child")};
}

NodeStatus DelayNode::tick() {
  if (!started_) {
    unsigned msec = 0;
    if (!get_input("delay_msec", &msec)) fail("delay_msec is not set");
    if (config().context == nullptr || !config().context->clock) {
      fail("Delay needs a clock: Tree::set_clock or Factory::set_clock");
    }
    started_ = true;
    until_ = now() + static_cast<TimeNs>(msec) * kNsPerMs;
    set_status(NodeStatus::kRunning);
  }
  if (now() < until_) return NodeStatus::kRunning;
  const NodeStatus s = child()->execute_tick();
  if (is_completed(s) || s == NodeStatus::kSkipped) {
    started_ = false;
    reset_child();
  }
  return s;
}

void DelayNode::halt() {
  started_ = false;
  DecoratorNode::halt();
}

// --- RunOnce --------------------------------------------------------------------------------
PortsList RunOnceNode::provided_ports() {
  return {input_port<bool>("then_skip", true,
                           "after the first completion return Skipped (else the first result)")};
}

NodeStatus RunOnceNode::tick() {
  bool then_skip = true;
  get_input("then_skip", &then_skip);
  if (done_) return then_skip ? NodeStatus::kSkipped : result_;
  set_status(NodeStatus::kRunning);
  const NodeStatus s = child()->execute_tick();
  if (is_completed(s)) {
    done_ = true;
    result_ = s;
    reset_child();
  }
  return s;
}

// --- SubTree --------------------------------------------------------------------------------
NodeStatus SubTreeNode::tick() {
  if (status() == NodeStatus::kIdle) set_status(NodeStatus::kRunning);
  const NodeStatus s = child()->execute_tick();
  if (is_completed(s)) reset_child();
  return s;
}

}  // namespace msh::autonomy::bt
