#include "scenarios/expected_fsm.hpp"

#include <algorithm>

#include "config/reader.hpp"
#include "msh/expected_fsm_yaml.hpp"

namespace msh::scenarios {
namespace {

using config::Node;

std::vector<std::string> names(const Node& list, const char* what) {
  if (!list.is_list()) list.fail(std::string(what) + ": expected a list of names");
  std::vector<std::string> out;
  for (const Node& n : list.items())
    out.push_back(n.as<std::string>(what));
  return out;
}

}  // namespace

ExpectedFsm ExpectedFsm::parse(const std::string& text, const std::string& name) {
  const Node root = Node::parse(text, name);
  root.require_map("expected FSM", {"states", "initial", "final", "priorities", "rules"});
  ExpectedFsm f;
  f.states_ = names(root["states"], "states");
  auto known = [&](const Node& at, const std::string& s) {
    if (std::find(f.states_.begin(), f.states_.end(), s) == f.states_.end()) {
      at.fail("unknown state '" + s + "'");
    }
  };
  f.initial_ = root.need<std::string>("initial");
  known(root["initial"], f.initial_);
  f.final_ = names(root["final"], "final");
  for (const auto& s : f.final_)
    known(root["final"], s);
  const auto prio = names(root["priorities"], "priorities");
  for (std::size_t i = 0; i < prio.size(); ++i) {
    if (!f.rank_.emplace(prio[i], static_cast<int>(i)).second) {
      root["priorities"].fail("event '" + prio[i] + "' listed twice");
    }
  }
  const Node rules = root["rules"];
  if (!rules.is_list()) root.fail("rules: expected a list");
  for (const Node& r : rules.items()) {
    r.require_map("rule", {"on", "in", "to"});
    const std::string to = r.need<std::string>("to");
    if (to != "reenter") known(r["to"], to);
    for (const auto& st : names(r["in"], "in")) {
      known(r["in"], st);
      for (const auto& ev : names(r["on"], "on")) {
        // The first rule that names (state, event) decides; a later one is a contradiction.
        const auto [it, fresh] =
            f.target_.emplace(std::make_pair(st, ev), to == "reenter" ? st : to);
        if (!fresh) r.fail("'" + ev + "' in " + st + " already has a rule (to " + it->second + ")");
      }
    }
  }
  return f;
}

ExpectedFsm ExpectedFsm::load_file(const std::string& path) {
  return parse(config::read_text_file(path, "the expected-FSM specification"), path);
}

const ExpectedFsm& ExpectedFsm::shipped() {
  static const ExpectedFsm spec = parse(kExpectedFsmYaml, "scenarios/data/expected-fsm.yaml");
  return spec;
}

std::string ExpectedFsm::target(const std::string& state, const std::string& event) const {
  const auto it = target_.find({state, event});
  return it == target_.end() ? std::string() : it->second;
}

bool ExpectedFsm::is_final(const std::string& state) const {
  return std::find(final_.begin(), final_.end(), state) != final_.end();
}

bool ExpectedFsm::knows_state(const std::string& state) const {
  return std::find(states_.begin(), states_.end(), state) != states_.end();
}

int ExpectedFsm::rank(const std::string& event) const {
  const auto it = rank_.find(event);
  return it == rank_.end() ? static_cast<int>(rank_.size()) : it->second;
}

}  // namespace msh::scenarios
