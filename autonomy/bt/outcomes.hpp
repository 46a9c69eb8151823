#pragma once
#include <string>

#include "autonomy/bt/tree.hpp"

namespace msh::autonomy::bt {

/// What a tree (or node) can possibly return, by static analysis of its structure.
/// Leaves: actions and conditions may return Success or Failure (NodeManifest::outcomes,
/// AlwaysSuccess only Success, AlwaysFailure only Failure) and are assumed to finish.
/// "Run forever" means: never returns Success or Failure, e.g. Repeat num_cycles=-1 or
/// RetryUntilSuccessful num_attempts=-1 with no Timeout above.
struct TreeOutcomes {
  bool can_succeed = false;
  bool can_fail = false;
  bool can_skip = false;  // may return Skipped (RunOnce then_skip, skip marks ignored)
  bool can_run_forever = false;
  std::string forever_path;    // path of the node that makes it never end ("" if none)
  std::string forever_reason;  // e.g. "Repeat num_cycles=-1 without a Timeout above"
};

/// Analyses the whole tree.
[[nodiscard]] TreeOutcomes analyze_outcomes(const Tree& tree);
/// Analyses the subtree rooted at `node`.
[[nodiscard]] TreeOutcomes analyze_outcomes(const TreeNode& node);

}  // namespace msh::autonomy::bt
