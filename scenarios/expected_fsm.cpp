#include "scenarios/expected_fsm.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "msh/expected_fsm_yaml.hpp"
#include "scenarios/yaml_checker.hpp"

namespace msh::scenarios {
namespace {

std::vector<std::string> names(const YamlChecker& yc, const YAML::Node& list, const char* what) {
  if (!list || !list.IsSequence()) yc.fail(list, std::string(what) + ": expected a list of names");
  std::vector<std::string> out;
  for (const auto& n : list)
    out.push_back(yc.as<std::string>(n, what));
  return out;
}

}  // namespace

ExpectedFsm ExpectedFsm::parse(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw YamlError(name, e.mark, e.msg);
  }
  const YamlChecker yc(name);
  yc.require_map(root, "expected FSM", {"states", "initial", "final", "priorities", "rules"});
  ExpectedFsm f;
  f.states_ = names(yc, root["states"], "states");
  auto known = [&](const YAML::Node& at, const std::string& s) {
    if (std::find(f.states_.begin(), f.states_.end(), s) == f.states_.end()) {
      yc.fail(at, "unknown state '" + s + "'");
    }
  };
  f.initial_ = yc.need<std::string>(root, "initial");
  known(root["initial"], f.initial_);
  f.final_ = names(yc, root["final"], "final");
  for (const auto& s : f.final_)
    known(root["final"], s);
  const auto prio = names(yc, root["priorities"], "priorities");
  for (std::size_t i = 0; i < prio.size(); ++i) {
    if (!f.rank_.emplace(prio[i], static_cast<int>(i)).second) {
      yc.fail(root["priorities"], "event '" + prio[i] + "' listed twice");
    }
  }
  const YAML::Node rules = root["rules"];
  if (!rules || !rules.IsSequence()) yc.fail(root, "rules: expected a list");
  for (const auto& r : rules) {
    yc.require_map(r, "rule", {"on", "in", "to"});
    const std::string to = yc.need<std::string>(r, "to");
    if (to != "reenter") known(r["to"], to);
    for (const auto& st : names(yc, r["in"], "in")) {
      known(r["in"], st);
      for (const auto& ev : names(yc, r["on"], "on")) {
        // The first rule that names (state, event) decides; a later one is a contradiction.
        const auto [it, fresh] =
            f.target_.emplace(std::make_pair(st, ev), to == "reenter" ? st : to);
        if (!fresh)
          yc.fail(r, "'" + ev + "' in " + st + " already has a rule (to " + it->second + ")");
      }
    }
  }
  return f;
}

ExpectedFsm ExpectedFsm::load_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw YamlError(path, YAML::Mark(), "cannot open the expected-FSM specification");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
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
