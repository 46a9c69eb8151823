// msh: the command-line front end of the simulator, the campaign runner and the tools.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>

#include "config/input_error.hpp"
#include "msh/commands.hpp"
#include "msh/version.hpp"

namespace {

struct Planned {
  const char* name;
  const char* description;
};

// Every subcommand of the product, with what it will do. Those that no cmd_*.cpp registers yet
// are listed anyway and say so when called, with exit code 2.
constexpr Planned kPlanned[] = {
    {"run", "run one trial of a scenario"},
    {"campaign", "run a Monte Carlo campaign"},
    {"report", "regenerate a campaign's report from its CSV/JSON"},
    {"merge", "merge shard directories of a campaign"},
    {"verify", "statically verify an autonomy configuration (FSM table + behavior trees)"},
    {"replay", "re-run a trial from its seed and check its digest"},
    {"terrain", "import or generate terrain, print its stats, write .bt and PNGs"},
    {"sitl", "expose a simulated vehicle as a PX4-like MAVLink endpoint"},
};

}  // namespace

int main(int argc, char** argv) {
  using msh::app::command_registry;
  CLI::App app{"msh - deterministic Mars Science Helicopter mission simulator and autonomy"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("msh ") + msh::kVersion);
  int verbosity = 0;
  bool quiet = false;
  app.add_flag("-v,--verbose", verbosity, "more log output (-vv for trace)");
  app.add_flag("-q,--quiet", quiet, "only warnings and errors");

  std::function<int()> action;
  for (const Planned& p : kPlanned) {
    auto& registry = command_registry();
    auto it = std::find_if(registry.begin(), registry.end(),
                           [&](const msh::app::CommandSpec& s) { return s.name == p.name; });
    if (it != registry.end()) {
      CLI::App* sub = app.add_subcommand(it->name, it->description);
      auto run = it->setup(*sub);
      sub->callback([&action, run] { action = run; });
    } else {
      CLI::App* sub = app.add_subcommand(p.name, std::string(p.description) + " (not built yet)");
      sub->allow_extras();
      std::string name = p.name;
      sub->callback([&action, name] {
        action = [name] {
          std::cerr << "msh " << name << ": not built yet in this version\n";
          return static_cast<int>(msh::app::kExitBadInput);
        };
      });
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return msh::app::kExitBadInput;
  }

  auto logger = spdlog::stderr_color_mt("msh");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%l] %v");
  spdlog::set_level(quiet            ? spdlog::level::warn
                    : verbosity >= 2 ? spdlog::level::trace
                    : verbosity == 1 ? spdlog::level::debug
                                     : spdlog::level::info);
  try {
    return action ? action() : static_cast<int>(msh::app::kExitBadInput);
  } catch (const msh::app::BadInput& e) {
    spdlog::error("{}", e.what());
    return msh::app::kExitBadInput;
  } catch (const msh::config::InputError& e) {  // a file or bytes from outside: bad input
    spdlog::error("{}", e.what());
    return msh::app::kExitBadInput;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return msh::app::kExitRunFailed;
  }
}
