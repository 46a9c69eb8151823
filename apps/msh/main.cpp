// msh: the command-line front end of the simulator, the campaign runner and the tools.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>
#include <vector>

#include "config/input_error.hpp"
#include "msh/commands.hpp"
#include "msh/version.hpp"

int main(int argc, char** argv) {
  using msh::app::command_registry;
  CLI::App app{"msh - deterministic Mars Science Helicopter mission simulator and autonomy"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("msh ") + msh::kVersion);
  int verbosity = 0;
  bool quiet = false;
  app.add_flag("-v,--verbose", verbosity, "more log output (-vv for trace)");
  app.add_flag("-q,--quiet", quiet, "only warnings and errors");

  // Every cmd_*.cpp registers its subcommand; listed by name (registration order is the
  // static initialisation order, which C++ leaves unspecified).
  std::vector<msh::app::CommandSpec> commands = command_registry();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  std::function<int()> action;
  for (const msh::app::CommandSpec& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    auto run = c.setup(*sub);
    sub->callback([&action, run] { action = run; });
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
