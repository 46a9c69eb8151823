#pragma once
#include <cstdint>
#include <string_view>

namespace msh::autonomy::bt {

/// Status of a behavior tree node, as BehaviorTree.CPP v4 names them. Skipped is returned to
/// the parent by a node that was asked not to run; the node itself stays Idle.
enum class NodeStatus : std::uint8_t { kIdle, kRunning, kSuccess, kFailure, kSkipped };

/// "IDLE", "RUNNING", "SUCCESS", "FAILURE", "SKIPPED" (BT.CPP's spelling).
[[nodiscard]] constexpr std::string_view to_string(NodeStatus s) {
  switch (s) {
    case NodeStatus::kIdle:
      return "IDLE";
    case NodeStatus::kRunning:
      return "RUNNING";
    case NodeStatus::kSuccess:
      return "SUCCESS";
    case NodeStatus::kFailure:
      return "FAILURE";
    case NodeStatus::kSkipped:
      return "SKIPPED";
  }
  return "?";
}

/// True for Success and Failure (a finished tick), as BT.CPP's isStatusCompleted.
[[nodiscard]] constexpr bool is_completed(NodeStatus s) {
  return s == NodeStatus::kSuccess || s == NodeStatus::kFailure;
}

}  // namespace msh::autonomy::bt
