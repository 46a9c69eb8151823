#include "autonomy/fsm/bt_state.hpp"

namespace msh::autonomy::fsm {

StateStatus BtState::tick(TimeNs /*now*/) {
  switch (tree_.tick_once()) {
    case bt::NodeStatus::kSuccess:
      return StateStatus::kSuccess;
    case bt::NodeStatus::kFailure:
      return StateStatus::kFailure;
    case bt::NodeStatus::kRunning:
      return StateStatus::kRunning;
    // A root that skipped did nothing this tick: treat as Success (nothing left to do), as
    // BT.CPP treats a skipped tree.
    case bt::NodeStatus::kSkipped:
      return StateStatus::kSuccess;
    case bt::NodeStatus::kIdle:
      return StateStatus::kIdle;
  }
  return StateStatus::kIdle;
}

}  // namespace msh::autonomy::fsm
