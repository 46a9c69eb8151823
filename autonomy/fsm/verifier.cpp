#include "autonomy/fsm/verifier.hpp"

#include <algorithm>
#include <deque>
#include <filesystem>

namespace msh::autonomy::fsm {

const char* to_string(FindingKind kind) {
  switch (kind) {
    case FindingKind::kUnknownEvent:
      return "unknown-event";
    case FindingKind::kUnreachableState:
      return "unreachable-state";
    case FindingKind::kNoPathToFinal:
      return "no-path-to-final";
    case FindingKind::kNoFinalState:
      return "no-final-state";
    case FindingKind::kTransitionFromFinal:
      return "transition-from-final";
    case FindingKind::kMissingTree:
      return "missing-tree";
    case FindingKind::kTreeLoadError:
      return "tree-load-error";
    case FindingKind::kMissingOutcomeTransition:
      return "missing-outcome-transition";
    case FindingKind::kTreeNeverEnds:
      return "tree-never-ends";
    case FindingKind::kTreeCannotSucceed:
      return "tree-cannot-succeed";
    case FindingKind::kTreeCannotFail:
      return "tree-cannot-fail";
  }
  return "?";
}

int VerifyReport::errors() const {
  return static_cast<int>(
      std::count_if(findings.begin(), findings.end(), [](const Finding& f) { return f.error; }));
}

namespace {

// Shortest paths (BFS over transitions in file order) from the initial state.
struct Paths {
  std::vector<StateId> parent;
  std::vector<EventId> via;
  std::vector<bool> reached;
};

Paths bfs_from(const TransitionTable& t, StateId start) {
  const size_t n = t.states().size();
  Paths p{std::vector<StateId>(n, kNone), std::vector<EventId>(n, kNone),
          std::vector<bool>(n, false)};
  std::deque<StateId> todo{start};
  p.reached[static_cast<size_t>(start)] = true;
  while (!todo.empty()) {
    const StateId s = todo.front();
    todo.pop_front();
    for (const Transition& tr : t.states()[static_cast<size_t>(s)].transitions) {
      if (p.reached[static_cast<size_t>(tr.to)]) continue;
      p.reached[static_cast<size_t>(tr.to)] = true;
      p.parent[static_cast<size_t>(tr.to)] = s;
      p.via[static_cast<size_t>(tr.to)] = tr.event;
      todo.push_back(tr.to);
    }
  }
  return p;
}

std::vector<std::string> path_to(const TransitionTable& t, const Paths& p, StateId target) {
  std::vector<std::string> rev;
  for (StateId s = target; s != kNone; s = p.parent[static_cast<size_t>(s)]) {
    rev.push_back(t.states()[static_cast<size_t>(s)].name);
    if (p.parent[static_cast<size_t>(s)] != kNone)
      rev.push_back("--" + t.events()[static_cast<size_t>(p.via[static_cast<size_t>(s)])] + "-->");
  }
  std::reverse(rev.begin(), rev.end());
  return rev;
}

// States from which a final state can be reached (backward closure).
std::vector<bool> can_reach_final(const TransitionTable& t) {
  const size_t n = t.states().size();
  std::vector<bool> ok(n, false);
  for (size_t i = 0; i < n; ++i)
    ok[i] = t.states()[i].final;
  bool changed = true;
  while (changed) {
    changed = false;
    for (size_t i = 0; i < n; ++i) {
      if (ok[i]) continue;
      for (const Transition& tr : t.states()[i].transitions)
        if (ok[static_cast<size_t>(tr.to)]) {
          ok[i] = true;
          changed = true;
          break;
        }
    }
  }
  return ok;
}

std::string join(const std::vector<std::string>& parts, const char* sep) {
  std::string out;
  for (const auto& p : parts)
    out += (out.empty() ? "" : sep) + p;
  return out;
}

// The checks, each appending its findings to `out` in table order.

void check_events(const TransitionTable& t, std::vector<Finding>& out) {
  for (const auto& u : t.unknown_events()) {
    Finding f;
    f.kind = FindingKind::kUnknownEvent;
    f.state = u.state;
    f.event = u.name;
    f.where = u.where;
    f.message = "event '" + u.name + "'" +
                (u.state.empty() ? " in priorities" : " of state '" + u.state + "'") +
                " is not an autonomy event (autonomy/event.hpp) and the configuration does not "
                "declare it under 'events'";
    out.push_back(std::move(f));
  }
  const auto& states = t.states();
  if (std::none_of(states.begin(), states.end(), [](const StateSpec& s) { return s.final; })) {
    Finding f;
    f.kind = FindingKind::kNoFinalState;
    f.where = SourceLocation{t.file(), 0, 0};
    f.message = "no state is marked 'final: true'";
    out.push_back(std::move(f));
  }
}

void check_unreachable(const TransitionTable& t, StateId id, std::vector<Finding>& out) {
  const auto& states = t.states();
  const StateSpec& s = states[static_cast<size_t>(id)];
  std::vector<std::string> into;
  for (const StateSpec& o : states)
    for (const Transition& tr : o.transitions)
      if (tr.to == id)
        into.push_back(o.name + " --" + t.events()[static_cast<size_t>(tr.event)] + "-->");
  Finding f;
  f.kind = FindingKind::kUnreachableState;
  f.state = s.name;
  f.where = s.where;
  f.message = "state '" + s.name + "' cannot be reached from the initial state '" +
              states[static_cast<size_t>(t.initial())].name + "'" +
              (into.empty() ? std::string(" (no transition leads to it)")
                            : " (only from unreachable states: " + join(into, ", ") + ")");
  out.push_back(std::move(f));
}

void check_dead_end(const TransitionTable& t, const Paths& paths, StateId id,
                    std::vector<Finding>& out) {
  // The counter-example: how we get there, and the trap we cannot leave.
  const auto& states = t.states();
  const StateSpec& s = states[static_cast<size_t>(id)];
  std::vector<std::string> trap;
  const Paths from_here = bfs_from(t, id);
  for (size_t j = 0; j < states.size(); ++j)
    if (from_here.reached[j]) trap.push_back(states[j].name);
  Finding f;
  f.kind = FindingKind::kNoPathToFinal;
  f.state = s.name;
  f.where = s.where;
  f.message = "no final state can be reached from '" + s.name +
              "' (dead end); states reachable from it: {" + join(trap, ", ") + "}";
  if (paths.reached[static_cast<size_t>(id)]) f.path = path_to(t, paths, id);
  out.push_back(std::move(f));
}

// A final state must have no transition, any other one one for Success and one for Failure.
void check_outgoing(const TransitionTable& t, const Paths& paths, StateId id,
                    std::vector<Finding>& out) {
  const auto& states = t.states();
  const StateSpec& s = states[static_cast<size_t>(id)];
  const bool reached = paths.reached[static_cast<size_t>(id)];
  if (s.final) {
    for (const Transition& tr : s.transitions) {
      Finding f;
      f.kind = FindingKind::kTransitionFromFinal;
      f.state = s.name;
      f.event = t.events()[static_cast<size_t>(tr.event)];
      f.where = tr.where;
      f.message = "final state '" + s.name + "' has a transition on '" + f.event + "' to '" +
                  states[static_cast<size_t>(tr.to)].name + "'";
      if (reached) {
        f.path = path_to(t, paths, id);
        f.path.push_back("--" + f.event + "-->");
        f.path.push_back(states[static_cast<size_t>(tr.to)].name);
      }
      out.push_back(std::move(f));
    }
    return;
  }
  for (const char* outcome : {"Success", "Failure"}) {
    const EventId e = t.event_id(outcome);
    if (t.next(id, e) != kNone) continue;
    Finding f;
    f.kind = FindingKind::kMissingOutcomeTransition;
    f.state = s.name;
    f.event = outcome;
    f.where = s.where;
    f.message = "state '" + s.name + "' has no transition for its BT's " + outcome +
                " (the FSM would stay there with a finished tree)";
    if (reached) {
      f.path = path_to(t, paths, id);
      f.path.push_back("--" + std::string(outcome) + "-->");
      f.path.push_back("(no transition)");
    }
    out.push_back(std::move(f));
  }
}

// The state's behaviour tree.
void check_tree(const TransitionTable& t, const Paths& paths, StateId id,
                const TreeAnalyzer& analyzer, std::vector<Finding>& out) {
  const StateSpec& s = t.states()[static_cast<size_t>(id)];
  auto tree_finding = [&](FindingKind kind, bool error, std::string message) {
    Finding f;
    f.kind = kind;
    f.error = error;
    f.state = s.name;
    f.where = s.tree_file.empty() ? s.where : SourceLocation{s.tree_file, 0, 0};
    f.message = std::move(message);
    if (paths.reached[static_cast<size_t>(id)]) f.path = path_to(t, paths, id);
    return f;
  };
  if (s.tree_file.empty()) {
    out.push_back(
        tree_finding(FindingKind::kMissingTree, true, "state '" + s.name + "' names no 'tree'"));
    return;
  }
  if (!std::filesystem::is_regular_file(s.tree_file)) {
    Finding f = tree_finding(FindingKind::kMissingTree, true,
                             "BT file of state '" + s.name + "' does not exist: " + s.tree_file);
    f.where = s.where;
    out.push_back(std::move(f));
    return;
  }
  if (!analyzer) return;
  const TreeAnalysis a = analyzer(s);
  if (!a.loaded) {
    out.push_back(tree_finding(FindingKind::kTreeLoadError, true,
                               "BT of state '" + s.name + "' does not load: " + a.error));
    return;
  }
  if (!a.can_succeed && !a.can_fail) {
    Finding f = tree_finding(FindingKind::kTreeNeverEnds, true,
                             "BT of state '" + s.name +
                                 "' can never return Success or Failure: the state never ends" +
                                 (a.node.empty() ? "" : " (because of node '" + a.node + "')"));
    f.node = a.node;
    if (!a.node_path.empty()) {
      f.path.push_back("[tree]");
      f.path.insert(f.path.end(), a.node_path.begin(), a.node_path.end());
    }
    out.push_back(std::move(f));
    return;
  }
  if (!a.can_succeed)
    out.push_back(tree_finding(FindingKind::kTreeCannotSucceed, false,
                               "BT of state '" + s.name + "' can never return Success"));
  if (!a.can_fail)
    out.push_back(tree_finding(FindingKind::kTreeCannotFail, false,
                               "BT of state '" + s.name + "' can never return Failure"));
}

}  // namespace

VerifyReport verify(const TransitionTable& t, const TreeAnalyzer& analyzer) {
  VerifyReport report;
  std::vector<Finding>& out = report.findings;
  const Paths paths = bfs_from(t, t.initial());
  check_events(t, out);
  const std::vector<bool> to_final = can_reach_final(t);
  for (size_t i = 0; i < t.states().size(); ++i) {
    const auto id = static_cast<StateId>(i);
    if (!paths.reached[i]) check_unreachable(t, id, out);
    if (!to_final[i]) check_dead_end(t, paths, id, out);
    check_outgoing(t, paths, id, out);
    check_tree(t, paths, id, analyzer, out);
  }
  return report;
}

std::string format(const Finding& f) {
  std::string out = std::string(f.error ? "error" : "note") + "[" + to_string(f.kind) + "] " +
                    f.where.str() + ": " + f.message;
  if (!f.path.empty()) out += "\n  path: " + join(f.path, " ");
  return out;
}

}  // namespace msh::autonomy::fsm
