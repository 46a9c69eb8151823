// `msh verify <autonomy config>`: the FSM/BT configuration's offline verification.
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "autonomy/coordinator.hpp"
#include "autonomy/fsm/bt_analyzer.hpp"
#include "autonomy/fsm/transition_table.hpp"
#include "autonomy/fsm/verifier.hpp"
#include "autonomy/nodes/register_mission_nodes.hpp"
#include "msh/commands.hpp"

namespace {

using namespace msh::autonomy;

int run_verify(const std::string& path, bool quiet) {
  // Bad input (config::InputError) reaches main, which exits 2.
  const fsm::TransitionTable table = fsm::TransitionTable::load_file(path);
  // Trees are built with the shipped node types (bound to a context that is never ticked).
  nodes::MissionContext context;
  const fsm::TreeAnalyzer analyzer = fsm::make_bt_analyzer(
      [&context](bt::Factory& f) { nodes::register_mission_nodes(f, &context); });
  fsm::VerifyReport report = fsm::verify(table, analyzer);

  // The parameters the configuration names must load too.
  if (!table.parameters_file().empty()) {
    try {
      (void)Coordinator::default_parameters(path);
    } catch (const std::exception& e) {
      fsm::Finding f;
      f.kind = fsm::FindingKind::kTreeLoadError;
      f.message = std::string("parameters do not load: ") + e.what();
      f.where = fsm::SourceLocation{table.parameters_file(), 0, 0};
      report.findings.push_back(f);
    }
  }

  for (const fsm::Finding& f : report.findings)
    if (f.error || !quiet) std::cout << fsm::format(f) << "\n";
  const int errors = report.errors();
  std::cout << path << ": " << table.states().size() << " states, " << errors << " error(s), "
            << report.findings.size() - static_cast<size_t>(errors) << " note(s)\n";
  return errors == 0 ? msh::app::kExitOk : msh::app::kExitRunFailed;
}

const msh::app::CommandRegistrar kReg{
    {"verify", "statically verify an autonomy configuration (FSM table + behavior trees)",
     [](CLI::App& sub) {
       auto path = std::make_shared<std::string>();
       auto quiet = std::make_shared<bool>(false);
       sub.add_option("config", *path,
                      "autonomy configuration YAML (e.g. autonomy/data/autonomy.yaml)")
           ->required();
       sub.add_flag("--errors-only", *quiet, "do not print notes");
       return [path, quiet] { return run_verify(*path, *quiet); };
     }}};

}  // namespace
