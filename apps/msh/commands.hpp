#pragma once
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CLI {
class App;
}
namespace msh::engine {
class Trace;
}
namespace msh::scenarios {
struct TrialRecord;
}

namespace msh::app {

/// Exit codes of `msh` (documented in the README).
enum ExitCode : int {
  kExitOk = 0,         // the job ran and succeeded
  kExitRunFailed = 1,  // the job ran and failed (a trial error, a digest mismatch, findings)
  kExitBadInput = 2,   // bad input or usage, or a subcommand not built yet
  kExitUnsafe = 3,     // `run` / `replay`: the trial ended crash, unsafe_landing, hung or invalid
};

/// Exit code of a single trial (`msh run`, `msh replay`): 1 on a run error, 3 on an unsafe or
/// invalid outcome, 0 otherwise.
int trial_exit_code(const scenarios::TrialRecord& r);

/// Thrown by a subcommand for bad user input; main prints the message and exits 2.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A subcommand: `setup` declares its options on the CLI11 subcommand and returns the action
/// that runs once parsing succeeded.
struct CommandSpec {
  std::string name;
  std::string description;
  std::function<std::function<int()>(CLI::App& sub)> setup;
};

/// The registered subcommands, in registration order.
std::vector<CommandSpec>& command_registry();

/// Registers a subcommand at static-initialisation time (used by the cmd_*.cpp files).
struct CommandRegistrar {
  explicit CommandRegistrar(CommandSpec spec) { command_registry().push_back(std::move(spec)); }
};

/// Creates an output directory up front (before a long run), or throws BadInput saying why.
void prepare_out_dir(const std::string& option, const std::filesystem::path& dir);

/// Writes a trial's trace.csv, series.csv and events.csv into dir (`msh run --out`,
/// `msh replay --out`).
void write_trial_outputs(const std::filesystem::path& dir, const engine::Trace& trace,
                         const scenarios::TrialRecord& record);

}  // namespace msh::app
