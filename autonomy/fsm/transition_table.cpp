#include "autonomy/fsm/transition_table.hpp"

#include <filesystem>

#include "autonomy/event.hpp"
#include "config/reader.hpp"

namespace msh::autonomy::fsm {

std::string SourceLocation::str() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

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

using config::Node;

SourceLocation at(const Node& node) {
  return SourceLocation{node.file(), node.line(), node.column()};
}

std::string resolve(const std::string& base_dir, const std::string& rel) {
  std::filesystem::path p(rel);
  if (p.is_absolute() || base_dir.empty()) return p.lexically_normal().string();
  return (std::filesystem::path(base_dir) / p).lexically_normal().string();
}

}  // namespace

TransitionTable TransitionTable::load_file(const std::string& path) {
  const std::string text = config::read_text_file(path, "the autonomy configuration");
  return parse(text, path, std::filesystem::path(path).parent_path().string());
}

void TransitionTable::read_events(const config::Node& list) {
  if (!list.is_list()) list.fail("events must be a list of names");
  for (const Node& e : list.items()) {
    const std::string name = e.as<std::string>("an event name");
    if (event_id(name) != kNone) e.fail("event '" + name + "' is already defined");
    events_.push_back(name);
  }
}

// Names first (so that transitions may name states declared later), then each state's keys;
// returns each state's transitions map.
std::vector<config::Node> TransitionTable::read_states(const config::Node& states,
                                                       const std::string& base_dir) {
  if (!states.is_map()) states.fail("states must be a mapping");
  if (states.size() == 0) states.fail("no states");
  for (const auto& [key, body] : states.entries()) {
    (void)body;
    StateSpec s;
    s.name = key.as<std::string>("a state name");
    s.where = at(key);
    if (state_id(s.name) != kNone) key.fail("duplicate state '" + s.name + "'");
    states_.push_back(std::move(s));
  }
  std::vector<Node> transitions(states_.size());
  StateId index = 0;
  for (const auto& [key, body] : states.entries()) {
    StateSpec& s = states_[static_cast<size_t>(index)];
    if (!body.is_null()) {
      if (!body.is_map()) body.fail("state '" + s.name + "' must be a mapping");
      body.require_map("state '" + s.name + "'",
                       {"initial", "final", "tree", "tree_id", "type", "transitions"});
      if (const Node v = body["initial"]) s.initial = v.as<bool>("initial");
      if (const Node v = body["final"]) s.final = v.as<bool>("final");
      if (const Node v = body["tree"]) s.tree_file = resolve(base_dir, v.as<std::string>("tree"));
      if (const Node v = body["tree_id"]) s.tree_id = v.as<std::string>("tree_id");
      if (const Node v = body["type"]) s.type = v.as<std::string>("type");
      transitions[static_cast<size_t>(index)] = body["transitions"];
    }
    if (s.initial) {
      if (initial_ != kNone)
        key.fail("second initial state '" + s.name + "' (first: '" +
                 states_[static_cast<size_t>(initial_)].name + "')");
      initial_ = index;
    }
    ++index;
  }
  if (initial_ == kNone) states.fail("no state has 'initial: true'");
  return transitions;
}

// Events may be unknown: recorded for the Verifier, not an error here.
void TransitionTable::read_transitions(StateSpec* s, const config::Node& map) {
  if (!map || map.is_null()) return;
  const std::string what = "transitions of '" + s->name + "'";
  if (!map.is_map()) map.fail(what + " must be a mapping");
  map.require_unique_keys(what);
  for (const auto& [key, value] : map.entries()) {
    const std::string event = key.as<std::string>("an event name");
    const std::string target = value.as<std::string>("a transition target");
    const StateId to = state_id(target);
    if (to == kNone) {
      value.fail("transition '" + event + "' of '" + s->name + "' goes to unknown state '" +
                 target + "'");
    }
    const EventId e = event_id(event);
    if (e == kNone) {
      unknown_events_.push_back({event, s->name, at(key)});
      continue;
    }
    s->transitions.push_back({e, to, at(key)});
  }
}

void TransitionTable::read_priorities(const config::Node& list) {
  rank_.assign(events_.size(), kNone);
  if (list) {
    if (!list.is_list()) list.fail("priorities must be a list");
    for (const Node& e : list.items()) {
      const std::string name = e.as<std::string>("an event name");
      const EventId id = event_id(name);
      if (id == kNone) {
        unknown_events_.push_back({name, "", at(e)});
        continue;
      }
      if (rank_[static_cast<size_t>(id)] != kNone) {
        e.fail("event '" + name + "' listed twice in priorities");
      }
      rank_[static_cast<size_t>(id)] = static_cast<int>(priority_order_.size());
      priority_order_.push_back(id);
    }
  }
  const int unlisted = static_cast<int>(priority_order_.size());
  for (int& r : rank_)
    if (r == kNone) r = unlisted;
}

TransitionTable TransitionTable::parse(const std::string& text, const std::string& file,
                                       const std::string& base_dir) {
  const Node root = Node::parse(text, file);
  if (!root || root.is_null()) throw config::InputError(file + ": empty configuration");
  if (!root.is_map()) root.fail("the autonomy configuration must be a mapping");
  root.require_map("the configuration", {"parameters", "events", "priorities", "states"});

  TransitionTable t;
  t.file_ = file;
  t.events_ = builtin_events();
  if (const Node p = root["parameters"]) {
    t.parameters_file_ = resolve(base_dir, p.as<std::string>("parameters"));
  }
  if (const Node e = root["events"]) t.read_events(e);
  const Node states = root["states"];
  if (!states) root.fail("missing 'states'");
  const std::vector<Node> transitions = t.read_states(states, base_dir);
  for (size_t i = 0; i < t.states_.size(); ++i)
    t.read_transitions(&t.states_[i], transitions[i]);
  t.read_priorities(root["priorities"]);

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
