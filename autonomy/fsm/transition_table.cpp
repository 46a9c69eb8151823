#include "autonomy/fsm/transition_table.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "autonomy/event.hpp"

namespace msh::autonomy::fsm {

std::string SourceLocation::str() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

ConfigError::ConfigError(const SourceLocation& where, const std::string& message)
    : msh::config::InputError(where.str() + ": " + message), where_(where) {}

const std::vector<std::string>& TransitionTable::builtin_events() {
  static const std::vector<std::string> kBuiltin = {
      events::kSuccess,
      events::kFailure,
      events::kBatteryLow,
      events::kBatteryCritical,
      events::kEmergencyBattery,
      events::kStateEstimatorFailure,
      events::kActuatorFailure,
      events::kAltimeterInconsistent,
      events::kLinkLost,
      events::kNoLandingSitesFound,
      events::kLandingSiteCheckFailed,
      events::kLandingSiteSearchFailed,
  };
  return kBuiltin;
}

namespace {

// Parsing context: the file name for error messages.
struct Parser {
  std::string file;

  [[nodiscard]] SourceLocation at(const YAML::Node& node) const {
    const YAML::Mark mark = node.Mark();
    if (mark.line < 0) return SourceLocation{file, 0, 0};
    return SourceLocation{file, mark.line + 1, mark.column + 1};
  }
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    throw ConfigError(at(node), message);
  }
  void expect_map(const YAML::Node& node, const std::string& what) const {
    if (!node.IsMap()) fail(node, what + " must be a mapping");
  }
  [[nodiscard]] std::string scalar(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + " must be a scalar");
    return node.Scalar();
  }
  [[nodiscard]] bool boolean(const YAML::Node& node, const std::string& what) const {
    const std::string s = scalar(node, what);
    if (s == "true") return true;
    if (s == "false") return false;
    fail(node, what + " must be true or false, not '" + s + "'");
  }
  // Iterates a mapping checking keys against `allowed` and rejecting duplicates.
  template <typename F>
  void for_each_key(const YAML::Node& map, const std::vector<std::string>& allowed,
                    const std::string& what, F&& f) const {
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string key = scalar(it->first, "a key of " + what);
      if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed)
          list += (list.empty() ? "" : ", ") + a;
        fail(it->first, "unknown key '" + key + "' in " + what + " (allowed: " + list + ")");
      }
      if (!seen.insert(key).second) fail(it->first, "duplicate key '" + key + "' in " + what);
      f(key, it->first, it->second);
    }
  }
};

std::string resolve(const std::string& base_dir, const std::string& rel) {
  std::filesystem::path p(rel);
  if (p.is_absolute() || base_dir.empty()) return p.lexically_normal().string();
  return (std::filesystem::path(base_dir) / p).lexically_normal().string();
}

}  // namespace

TransitionTable TransitionTable::load_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(SourceLocation{path, 0, 0}, "cannot open the autonomy configuration");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse(ss.str(), path, dir);
}

TransitionTable TransitionTable::parse(const std::string& text, const std::string& file,
                                       const std::string& base_dir) {
  Parser p{file};
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(SourceLocation{file, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  if (!root || root.IsNull()) throw ConfigError(SourceLocation{file, 0, 0}, "empty configuration");
  p.expect_map(root, "the autonomy configuration");

  TransitionTable t;
  t.file_ = file;
  t.events_ = builtin_events();

  YAML::Node states_node;
  YAML::Node priorities_node;
  bool have_states = false;
  bool have_priorities = false;
  p.for_each_key(root, {"parameters", "events", "priorities", "states"}, "the configuration",
                 [&](const std::string& key, const YAML::Node& /*k*/, const YAML::Node& v) {
                   if (key == "parameters") {
                     t.parameters_file_ = resolve(base_dir, p.scalar(v, "parameters"));
                   } else if (key == "events") {
                     if (!v.IsSequence()) p.fail(v, "events must be a list of names");
                     for (const auto& e : v) {
                       const std::string name = p.scalar(e, "an event name");
                       if (t.event_id(name) != kNone)
                         p.fail(e, "event '" + name + "' is already defined");
                       t.events_.push_back(name);
                     }
                   } else if (key == "priorities") {
                     priorities_node = v;
                     have_priorities = true;
                   } else {
                     states_node = v;
                     have_states = true;
                   }
                 });
  if (!have_states) p.fail(root, "missing 'states'");
  p.expect_map(states_node, "states");
  if (states_node.size() == 0) p.fail(states_node, "no states");

  // First pass: names, so that transitions may name states declared later.
  for (auto it = states_node.begin(); it != states_node.end(); ++it) {
    StateSpec s;
    s.name = p.scalar(it->first, "a state name");
    s.where = p.at(it->first);
    if (t.state_id(s.name) != kNone) p.fail(it->first, "duplicate state '" + s.name + "'");
    t.states_.push_back(std::move(s));
  }
  std::vector<YAML::Node> transition_nodes(t.states_.size());
  StateId index = 0;
  for (auto it = states_node.begin(); it != states_node.end(); ++it, ++index) {
    StateSpec& s = t.states_[static_cast<size_t>(index)];
    const YAML::Node body = it->second;
    if (body.IsNull()) continue;
    p.expect_map(body, "state '" + s.name + "'");
    p.for_each_key(body, {"initial", "final", "tree", "tree_id", "type", "transitions"},
                   "state '" + s.name + "'",
                   [&](const std::string& key, const YAML::Node& /*k*/, const YAML::Node& v) {
                     if (key == "initial") {
                       s.initial = p.boolean(v, "initial");
                     } else if (key == "final") {
                       s.final = p.boolean(v, "final");
                     } else if (key == "tree") {
                       s.tree_file = resolve(base_dir, p.scalar(v, "tree"));
                     } else if (key == "tree_id") {
                       s.tree_id = p.scalar(v, "tree_id");
                     } else if (key == "type") {
                       s.type = p.scalar(v, "type");
                     } else {
                       transition_nodes[static_cast<size_t>(index)] = v;
                     }
                   });
    if (s.initial) {
      if (t.initial_ != kNone)
        p.fail(it->first, "second initial state '" + s.name + "' (first: '" +
                              t.states_[static_cast<size_t>(t.initial_)].name + "')");
      t.initial_ = index;
    }
  }
  if (t.initial_ == kNone) p.fail(states_node, "no state has 'initial: true'");

  // Transitions (events may be unknown: recorded for the Verifier, not an error here).
  for (size_t i = 0; i < t.states_.size(); ++i) {
    const YAML::Node& tn = transition_nodes[i];
    if (!tn || tn.IsNull()) continue;
    StateSpec& s = t.states_[i];
    p.expect_map(tn, "transitions of '" + s.name + "'");
    p.for_each_key(tn, {}, "transitions of '" + s.name + "'",
                   [&](const std::string& event, const YAML::Node& k, const YAML::Node& v) {
                     const std::string target = p.scalar(v, "a transition target");
                     const StateId to = t.state_id(target);
                     if (to == kNone)
                       p.fail(v, "transition '" + event + "' of '" + s.name +
                                     "' goes to unknown state '" + target + "'");
                     const EventId e = t.event_id(event);
                     if (e == kNone) {
                       t.unknown_events_.push_back({event, s.name, p.at(k)});
                       return;
                     }
                     s.transitions.push_back({e, to, p.at(k)});
                   });
  }

  // Priorities.
  t.rank_.assign(t.events_.size(), kNone);
  if (have_priorities) {
    if (!priorities_node.IsSequence()) p.fail(priorities_node, "priorities must be a list");
    for (const auto& e : priorities_node) {
      const std::string name = p.scalar(e, "an event name");
      const EventId id = t.event_id(name);
      if (id == kNone) {
        t.unknown_events_.push_back({name, "", p.at(e)});
        continue;
      }
      if (t.rank_[static_cast<size_t>(id)] != kNone)
        p.fail(e, "event '" + name + "' listed twice in priorities");
      t.rank_[static_cast<size_t>(id)] = static_cast<int>(t.priority_order_.size());
      t.priority_order_.push_back(id);
    }
  }
  const int unlisted = static_cast<int>(t.priority_order_.size());
  for (int& r : t.rank_)
    if (r == kNone) r = unlisted;

  t.next_.assign(t.states_.size(), std::vector<StateId>(t.events_.size(), kNone));
  for (size_t i = 0; i < t.states_.size(); ++i)
    for (const Transition& tr : t.states_[i].transitions)
      t.next_[i][static_cast<size_t>(tr.event)] = tr.to;
  return t;
}

StateId TransitionTable::state_id(std::string_view name) const {
  for (size_t i = 0; i < states_.size(); ++i)
    if (states_[i].name == name) return static_cast<StateId>(i);
  return kNone;
}

EventId TransitionTable::event_id(std::string_view name) const {
  for (size_t i = 0; i < events_.size(); ++i)
    if (events_[i] == name) return static_cast<EventId>(i);
  return kNone;
}

StateId TransitionTable::next(StateId state, EventId event) const {
  if (state < 0 || static_cast<size_t>(state) >= next_.size()) return kNone;
  if (event < 0 || static_cast<size_t>(event) >= events_.size()) return kNone;
  return next_[static_cast<size_t>(state)][static_cast<size_t>(event)];
}

int TransitionTable::priority(EventId event) const {
  if (event < 0 || static_cast<size_t>(event) >= rank_.size())
    return static_cast<int>(priority_order_.size());
  return rank_[static_cast<size_t>(event)];
}

}  // namespace msh::autonomy::fsm
