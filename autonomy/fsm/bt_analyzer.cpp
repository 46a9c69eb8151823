#include "autonomy/fsm/bt_analyzer.hpp"

#include <utility>

#include "autonomy/bt/outcomes.hpp"

namespace msh::autonomy::fsm {

TreeAnalyzer make_bt_analyzer(std::function<void(bt::Factory&)> register_nodes) {
  return [register_nodes = std::move(register_nodes)](const StateSpec& spec) {
    TreeAnalysis a;
    try {
      bt::Factory factory;
      if (register_nodes) register_nodes(factory);
      factory.register_behavior_tree_from_file(spec.tree_file);
      const std::string id = spec.tree_id.empty() ? factory.main_tree_id() : spec.tree_id;
      const bt::Tree tree = id.empty() ? factory.create_main_tree() : factory.create_tree(id);
      const bt::TreeOutcomes o = bt::analyze_outcomes(tree);
      a.loaded = true;
      a.can_succeed = o.can_succeed || o.can_skip;  // a skipped root ends the state as Success
      a.can_fail = o.can_fail;
      a.can_run_forever = o.can_run_forever;
      a.node = o.forever_path;
      if (!o.forever_path.empty()) {
        a.node_path.push_back(o.forever_path);
        if (!o.forever_reason.empty()) a.node_path.push_back("(" + o.forever_reason + ")");
      }
    } catch (const std::exception& e) {
      a.loaded = false;
      a.error = e.what();
    }
    return a;
  };
}

}  // namespace msh::autonomy::fsm
