#pragma once
#include <functional>

#include "autonomy/bt/factory.hpp"
#include "autonomy/fsm/verifier.hpp"

namespace msh::autonomy::fsm {

/// A TreeAnalyzer on the BT engine: builds each state's tree with a factory made by
/// `make_factory` (which registers the node types, e.g. register_mission_nodes on a dummy
/// context) and runs bt::analyze_outcomes on it.
TreeAnalyzer make_bt_analyzer(std::function<void(bt::Factory&)> register_nodes);

}  // namespace msh::autonomy::fsm
