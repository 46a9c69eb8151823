// libFuzzer target: the scenario and campaign readers on arbitrary YAML (the first byte picks
// which). Property: bad input ends in a msh::config::InputError (a clear error with file:line:col,
// exit 2 in the CLI) and nothing else. The readers take a path: the input goes through a file.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "config/input_error.hpp"
#include "montecarlo/campaign_spec.hpp"
#include "scenarios/scenario_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const std::string path = "/tmp/msh-fuzz-" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    if (data[0] % 2 == 0) {
      (void)msh::scenarios::load_scenario_spec(path);
    } else {
      (void)msh::montecarlo::load_campaign_spec(path);
    }
  } catch (const msh::config::InputError&) {
    // refused with a clear error
  }
  return 0;
}
