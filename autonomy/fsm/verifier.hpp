#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "autonomy/fsm/transition_table.hpp"

namespace msh::autonomy::fsm {

/// What a finding is about.
enum class FindingKind : std::uint8_t {
  kUnknownEvent,              // an event named in the table is not known
  kUnreachableState,          // no path from the initial state
  kNoPathToFinal,             // dead end: no final state reachable from this state
  kNoFinalState,              // the table has no final state at all
  kTransitionFromFinal,       // a final state has an outgoing transition
  kMissingTree,               // a state names no BT, or the file does not exist
  kTreeLoadError,             // the BT does not load
  kMissingOutcomeTransition,  // a non-final state has no transition for Success or Failure
  kTreeNeverEnds,             // the BT can return neither Success nor Failure
  kTreeCannotSucceed,         // note: the BT can never return Success
  kTreeCannotFail,            // note: the BT can never return Failure
};

/// "unknown-event", "unreachable-state", ...
const char* to_string(FindingKind kind);

/// One verifier result. Notes are informative; errors make the configuration fail.
struct Finding {
  FindingKind kind = FindingKind::kUnknownEvent;
  bool error = true;
  std::string state;              // the state concerned ("" if none)
  std::string event;              // the event concerned ("" if none)
  std::string node;               // the BT node concerned (its path in the tree, "" if none)
  std::string message;            // what is wrong, in words
  std::vector<std::string> path;  // counter-example: "Idle", "--Success-->", "Init", ...
  SourceLocation where;           // place in the YAML or XML
};

/// What the verifier needs to know about one state's BT (supplied by a TreeAnalyzer, so the
/// FSM does not depend on the BT engine).
struct TreeAnalysis {
  bool loaded = false;                 // the tree was built
  std::string error;                   // load error ("file:line: ...") when !loaded
  bool can_succeed = false;            // some execution returns Success
  bool can_fail = false;               // some execution returns Failure
  bool can_run_forever = false;        // some execution keeps Running forever
  std::string node;                    // the node that makes it never end (path), if known
  std::vector<std::string> node_path;  // root-to-node path explaining it, if known
};

/// Loads and analyses the BT of one state (spec.tree_file / spec.tree_id).
using TreeAnalyzer = std::function<TreeAnalysis(const StateSpec& spec)>;

/// All findings for one configuration.
struct VerifyReport {
  std::vector<Finding> findings;
  /// Number of errors (notes excluded).
  [[nodiscard]] int errors() const;
  /// True when there is no error.
  [[nodiscard]] bool clean() const { return errors() == 0; }
};

/// The FSM's offline verification (the paper's deadlock-freedom check and more): unknown
/// events, reachability from the initial state, a path to a final state from every state, no
/// transition out of a final state, a loadable BT per state, Success and Failure transitions
/// in every non-final state, and per BT whether it can succeed / fail / never end. Findings
/// come in a deterministic order (table order). `analyzer` may be empty: trees are then only
/// checked to exist on disk.
VerifyReport verify(const TransitionTable& table, const TreeAnalyzer& analyzer);

/// Human-readable finding: "error[kind] where: message\n  path: A --E--> B".
std::string format(const Finding& finding);

}  // namespace msh::autonomy::fsm
