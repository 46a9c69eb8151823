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

// --- RetryUntilSuccessful / Repeat -----------------------------------------------------------
NodeStatus DecoratorNode::tick_looping(int limit, int* count, bool* all_skipped,
                                       NodeStatus again_on) {
  bool loop = *count < limit || limit == -1;
  if (status() == NodeStatus::kIdle) *all_skipped = true;
  set_status(NodeStatus::kRunning);
  while (loop) {
    const NodeStatus s = child()->execute_tick();
    *all_skipped = *all_skipped && s == NodeStatus::kSkipped;
    if (s == NodeStatus::kRunning) return s;
    reset_child();
    if (s == NodeStatus::kSkipped) return s;
    if (s != again_on) {
      *count = 0;
      return s;
    }
    ++*count;
    loop = *count < limit || limit == -1;
    // Unbounded: yield between runs so that one tick can never loop forever.
    if (limit == -1) return NodeStatus::kRunning;
  }
  *count = 0;
  return *all_skipped ? NodeStatus::kSkipped : again_on;
}

NodeStatus DecoratorNode::tick_child_once(bool* started) {
  const NodeStatus s = child()->execute_tick();
  if (is_completed(s) || s == NodeStatus::kSkipped) {
    *started = false;
    reset_child();
  }
  return s;
}

PortsList RetryUntilSuccessfulNode::provided_ports() {
  return {input_port<int>("num_attempts", "attempts before failing (-1: forever)")};
}

NodeStatus RetryUntilSuccessfulNode::tick() {
  int max_attempts = 0;
  if (!get_input("num_attempts", &max_attempts)) fail("num_attempts is not set");
  return tick_looping(max_attempts, &tries_, &all_skipped_, NodeStatus::kFailure);
}

void RetryUntilSuccessfulNode::halt() {
  tries_ = 0;
  DecoratorNode::halt();
}

PortsList RepeatNode::provided_ports() {
  return {input_port<int>("num_cycles", "repetitions (-1: forever)")};
}

NodeStatus RepeatNode::tick() {
  int cycles = 0;
  if (!get_input("num_cycles", &cycles)) fail("num_cycles is not set");
  return tick_looping(cycles, &repeats_, &all_skipped_, NodeStatus::kSuccess);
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
  return tick_child_once(&started_);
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
  return tick_child_once(&started_);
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

// --- KeepRunningUntilFailure -----------------------------------------------------------------
NodeStatus KeepRunningUntilFailureNode::tick() {
  set_status(NodeStatus::kRunning);
  const NodeStatus s = child()->execute_tick();
  if (is_completed(s)) reset_child();
  return s == NodeStatus::kSuccess ? NodeStatus::kRunning : s;
}

// --- SubTree --------------------------------------------------------------------------------
NodeStatus SubTreeNode::tick() {
  if (status() == NodeStatus::kIdle) set_status(NodeStatus::kRunning);
  const NodeStatus s = child()->execute_tick();
  if (is_completed(s)) reset_child();
  return s;
}

}  // namespace msh::autonomy::bt
