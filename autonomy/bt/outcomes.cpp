#include "autonomy/bt/outcomes.hpp"

#include <algorithm>
#include <cstddef>

#include "autonomy/bt/decorator_nodes.hpp"

// Static outcome analysis. For every node we compute which results are possible in some
// execution ("may" semantics): Success, Failure, Skipped, or never finishing. Leaves finish
// with the outcomes their manifest allows; the composition rules mirror the node semantics.

namespace msh::autonomy::bt {

namespace {

/// The literal value of an int/unsigned port, or nullopt for references/unset.
std::optional<long long> literal_int(const TreeNode& n, std::string_view port) {
  const PortBinding* b = n.port(port);
  if (b == nullptr || b->entry != nullptr) return std::nullopt;
  if (const int* v = b->literal.get_if<int>()) return *v;
  if (const unsigned* v = b->literal.get_if<unsigned>()) return *v;
  if (const bool* v = b->literal.get_if<bool>()) return *v ? 1 : 0;
  return std::nullopt;
}

void set_forever(TreeOutcomes* o, const TreeOutcomes& cause) {
  if (!o->can_run_forever) {
    o->can_run_forever = true;
    o->forever_path = cause.forever_path;
    o->forever_reason = cause.forever_reason;
  }
}

void set_forever(TreeOutcomes* o, const TreeNode& n, std::string reason) {
  if (!o->can_run_forever) {
    o->can_run_forever = true;
    o->forever_path = n.path();
    o->forever_reason = std::move(reason);
  }
}

TreeOutcomes analyze(const TreeNode& n);

/// Sequence-like (stop_on_fail) or Fallback-like composition over children in order.
TreeOutcomes compose_ordered(const TreeNode& n, bool sequence) {
  TreeOutcomes o;
  bool reach = true;       // can execution reach child i
  bool any_final = false;  // some reached child gave the "continue" outcome other than skip
  bool all_skip = true;    // every child can be skipped
  for (const TreeNode* c : n.children()) {
    const TreeOutcomes co = analyze(*c);
    if (!reach) break;
    const bool stop = sequence ? co.can_fail : co.can_succeed;
    const bool cont = sequence ? co.can_succeed : co.can_fail;
    if (stop) (sequence ? o.can_fail : o.can_succeed) = true;
    if (co.can_run_forever) set_forever(&o, co);
    any_final = any_final || cont;
    all_skip = all_skip && co.can_skip;
    reach = cont || co.can_skip;
  }
  if (reach) {
    if (any_final) (sequence ? o.can_succeed : o.can_fail) = true;
    if (all_skip) o.can_skip = true;
  }
  return o;
}

TreeOutcomes analyze_parallel(const TreeNode& n) {
  TreeOutcomes o;
  const auto kids = n.children();
  const long long count = static_cast<long long>(kids.size());
  auto thr = [count](std::optional<long long> t, long long dflt) {
    const long long v = t.value_or(dflt);
    return v >= 0 ? v : std::max(0LL, count + v + 1);
  };
  const long long need_s = thr(literal_int(n, "success_count"), -1);
  const long long need_f = thr(literal_int(n, "failure_count"), 1);
  long long can_s = 0;
  long long can_f = 0;
  long long s_only = 0;
  long long both = 0;
  long long hang = 0;
  const TreeOutcomes* hang_cause = nullptr;
  std::vector<TreeOutcomes> results;
  results.reserve(kids.size());
  for (const TreeNode* c : kids)
    results.push_back(analyze(*c));
  for (const TreeOutcomes& r : results) {
    can_s += r.can_succeed ? 1 : 0;
    can_f += r.can_fail ? 1 : 0;
    if (r.can_run_forever) {
      ++hang;
      if (hang_cause == nullptr) hang_cause = &r;
    } else if (r.can_succeed && r.can_fail) {
      ++both;
    } else if (r.can_succeed) {
      ++s_only;
    }
  }
  o.can_succeed = can_s >= need_s;
  o.can_fail = can_f >= std::min(need_f, count - need_s + 1);
  if (hang > 0) {
    // Let every child that can hang hang; the others finish. Parallel never ends when some
    // split of their results reaches neither threshold.
    const long long k = count - hang;
    for (long long s = s_only; s <= s_only + both; ++s) {
      const long long f = k - s;
      if (s < need_s && f < need_f && count - f >= need_s) {
        set_forever(&o, *hang_cause);
        break;
      }
    }
  }
  return o;
}

/// IfThenElse / WhileDoElse: the condition's Success leads to the second child, its Failure to
/// the third (or Failure when there are two children).
TreeOutcomes analyze_if_then_else(const TreeNode& n) {
  const auto kids = n.children();
  const TreeOutcomes c = analyze(*kids[0]);
  TreeOutcomes o;
  if (c.can_run_forever) set_forever(&o, c);
  auto take = [&o](const TreeOutcomes& b) {
    o.can_succeed = o.can_succeed || b.can_succeed;
    o.can_fail = o.can_fail || b.can_fail;
    o.can_skip = o.can_skip || b.can_skip;
    if (b.can_run_forever) set_forever(&o, b);
  };
  if (c.can_succeed) take(analyze(*kids[1]));
  if (c.can_fail) {
    if (kids.size() == 3) {
      take(analyze(*kids[2]));
    } else {
      o.can_fail = true;
    }
  }
  o.can_skip = o.can_skip || c.can_skip;
  return o;
}

TreeOutcomes analyze(const TreeNode& n) {
  const std::string& id = n.registration_id();
  const auto kids = n.children();
  TreeOutcomes o;
  switch (n.category()) {
    case NodeCategory::kAction:
    case NodeCategory::kCondition:
      o.can_succeed = n.config().outcomes.can_succeed;
      o.can_fail = n.config().outcomes.can_fail;
      return o;
    case NodeCategory::kSubTree:
      return kids.empty() ? o : analyze(*kids.front());
    case NodeCategory::kControl:
      if (id == "Sequence" || id == "ReactiveSequence" || id == "SequenceWithMemory") {
        return compose_ordered(n, true);
      }
      if (id == "Fallback" || id == "ReactiveFallback") return compose_ordered(n, false);
      if (id == "Parallel") return analyze_parallel(n);
      if (id == "IfThenElse" || id == "WhileDoElse") return analyze_if_then_else(n);
      // Unknown control node: anything its children can do, plus either result.
      o.can_succeed = o.can_fail = true;
      for (const TreeNode* c : kids) {
        const TreeOutcomes co = analyze(*c);
        if (co.can_run_forever) set_forever(&o, co);
      }
      return o;
    case NodeCategory::kDecorator:
      break;
  }
  if (kids.empty()) return o;
  const TreeOutcomes c = analyze(*kids.front());
  o = c;
  if (id == "Inverter") {
    std::swap(o.can_succeed, o.can_fail);
  } else if (id == "ForceSuccess") {
    o.can_succeed = c.can_succeed || c.can_fail;
    o.can_fail = false;
  } else if (id == "ForceFailure") {
    o.can_fail = c.can_succeed || c.can_fail;
    o.can_succeed = false;
  } else if (id == "Timeout") {
    const auto msec = literal_int(n, "msec");
    if (!msec || *msec > 0) {
      o.can_fail = true;
      o.can_run_forever = false;
      o.forever_path.clear();
      o.forever_reason.clear();
    }
  } else if (id == "Repeat") {
    if (literal_int(n, "num_cycles") == -1) {
      o.can_succeed = false;
      if (c.can_succeed) {
        set_forever(&o, n, "Repeat num_cycles=-1 without a Timeout above");
      }
    } else if (literal_int(n, "num_cycles") == 0) {
      o.can_succeed = true;
    }
  } else if (id == "RetryUntilSuccessful") {
    if (literal_int(n, "num_attempts") == -1) {
      o.can_fail = false;
      if (c.can_fail) {
        set_forever(&o, n, "RetryUntilSuccessful num_attempts=-1 without a Timeout above");
      }
    }
  } else if (id == "KeepRunningUntilFailure") {
    o.can_succeed = false;
    if (c.can_succeed) set_forever(&o, n, "KeepRunningUntilFailure whose child may always succeed");
  } else if (id == "RunOnce") {
    if (literal_int(n, "then_skip").value_or(1) != 0) o.can_skip = true;
  } else if (id != "Delay") {
    // Unknown decorator: either result, hangs only when its child does.
    o.can_succeed = o.can_fail = true;
  }
  return o;
}

}  // namespace

TreeOutcomes analyze_outcomes(const TreeNode& node) {
  return analyze(node);
}

TreeOutcomes analyze_outcomes(const Tree& tree) {
  if (tree.root() == nullptr) return {};
  return analyze(*tree.root());
}

}  // namespace msh::autonomy::bt
