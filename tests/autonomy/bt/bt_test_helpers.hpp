#pragma once
#include <deque>
#include <map>
#include <string>

#include "autonomy/bt/factory.hpp"

namespace msh::autonomy::bt::testing {

/// Scripted behaviour and call counters of one probe node (looked up by node name).
struct Probe {
  NodeStatus start_result = NodeStatus::kSuccess;    // on_start / condition result
  NodeStatus running_result = NodeStatus::kRunning;  // on_running result
  std::deque<NodeStatus> script;                     // consumed by on_start before start_result
  int starts = 0;
  int runs = 0;
  int halts = 0;
};

/// A stateful action driven by its Probe.
class ProbeAction final : public StatefulActionNode {
 public:
  ProbeAction(const std::string& name, const NodeConfig& config, Probe* p)
      : StatefulActionNode(name, config), p_(p) {}

 private:
  NodeStatus on_start() override {
    ++p_->starts;
    if (!p_->script.empty()) {
      const NodeStatus s = p_->script.front();
      p_->script.pop_front();
      return s;
    }
    return p_->start_result;
  }
  NodeStatus on_running() override {
    ++p_->runs;
    return p_->running_result;
  }
  void on_halted() override { ++p_->halts; }
  Probe* p_;
};

/// A condition driven by its Probe (start_result).
class ProbeCondition final : public ConditionNode {
 public:
  ProbeCondition(const std::string& name, const NodeConfig& config, Probe* p)
      : ConditionNode(name, config), p_(p) {}

 private:
  NodeStatus on_tick() override {
    ++p_->starts;
    return p_->start_result;
  }
  Probe* p_;
};

/// Factory with probe node types "Act" (stateful action) and "Cond" (condition), each node's
/// Probe found by its name in `probes`, a scripted clock, and a few port-carrying nodes.
struct ProbeFactory {
  Factory factory;
  std::map<std::string, Probe> probes;
  TimeNs clock_ns = 0;

  ProbeFactory() {
    NodeManifest act{"Act", NodeCategory::kAction, {}, "probe action", {}};
    factory.register_builder(act, [this](const std::string& name, const NodeConfig& c) {
      return std::unique_ptr<TreeNode>(std::make_unique<ProbeAction>(name, c, &probes[name]));
    });
    NodeManifest cond{"Cond", NodeCategory::kCondition, {}, "probe condition", {}};
    factory.register_builder(cond, [this](const std::string& name, const NodeConfig& c) {
      return std::unique_ptr<TreeNode>(std::make_unique<ProbeCondition>(name, c, &probes[name]));
    });
    factory.register_simple_action("SetInt",
                                   [](TreeNode& n) {
                                     n.set_output("out", n.get_input<int>("value").value_or(7));
                                     return NodeStatus::kSuccess;
                                   },
                                   {optional_input_port<int>("value"), output_port<int>("out")});
    factory.register_simple_action("SetText",
                                   [](TreeNode& n) {
                                     n.set_output<std::string>("out", "hello");
                                     return NodeStatus::kSuccess;
                                   },
                                   {output_port<std::string>("out")});
    factory.register_simple_condition("IsPositive",
                                      [](TreeNode& n) {
                                        const auto v = n.get_input<int>("value");
                                        return v && *v > 0 ? NodeStatus::kSuccess
                                                           : NodeStatus::kFailure;
                                      },
                                      {input_port<int>("value", "must be > 0")});
    factory.set_clock([this] { return clock_ns; });
  }

  /// Wraps a tree body into a BTCPP v4 document and builds it.
  /// Each call registers a new tree "T<n>" (tree IDs are unique per factory).
  Tree build(const std::string& body, std::shared_ptr<Blackboard> parent = {}) {
    const std::string id = "T" + std::to_string(++built);
    return factory.create_tree_from_text("<root BTCPP_format=\"4\" main_tree_to_execute=\"" + id +
                                             "\">\n<BehaviorTree ID=\"" + id + "\">\n" + body +
                                             "\n</BehaviorTree>\n</root>",
                                         std::move(parent));
  }
  int built = 0;
};

}  // namespace msh::autonomy::bt::testing
